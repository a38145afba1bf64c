// DictionaryEditor: in-place value replacement and entry creation keep every other byte.
#include <gtest/gtest.h>

#include "DictionaryTestHelpers.hpp"
#include "io/DictionaryEditor.hpp"

namespace spherule {
namespace {

using test::errorOf;
using test::readAll;
using test::ScratchDir;

const std::string controlDict =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "| header comment                                                              |\n"
    "\\*---------------------------------------------------------------------------*/\n"
    "FoamFile\n{\n    version     2.0;\n    object      controlDict;\n}\n"
    "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
    "startFrom       startTime;\n"
    "endTime         0.5;      // seconds\n"
    "deltaT\t\t1e-4;\n"
    "rho             [1 -3 0 0 0 0 0] 1100;\n"
    "functions\n{\n    minMax\n    {\n        type    fieldMinMax;\n    }\n}\n"
    "inline { a 1; }\n"
    "empty;\n"
    "\n// ************************************************************************* //\n";

DictionaryEditor editorFor(const std::string& text) { return DictionaryEditor(text, "system/controlDict", "system/controlDict"); }

// `text` with its first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(DictionaryEditor, ValueSpanCoversExactlyTheValue)
{
    const DictionaryEditor e = editorFor(controlDict);
    const auto span = e.valueSpan("endTime");
    ASSERT_TRUE(span);
    EXPECT_EQ(controlDict.substr(span->begin, span->end - span->begin), "0.5");
    const auto rho = e.valueSpan("rho");
    EXPECT_EQ(controlDict.substr(rho->begin, rho->end - rho->begin), "[1 -3 0 0 0 0 0] 1100");
    const auto block = e.valueSpan("inline");
    EXPECT_EQ(controlDict.substr(block->begin, block->end - block->begin), "{ a 1; }");
    const auto nested = e.valueSpan("functions/minMax.type");  // both separators
    EXPECT_EQ(controlDict.substr(nested->begin, nested->end - nested->begin), "fieldMinMax");
    EXPECT_FALSE(e.valueSpan("nothing"));
    EXPECT_FALSE(e.valueSpan("functions.nothing"));
}

TEST(DictionaryEditor, ReplacingChangesOnlyTheValueBytes)
{
    DictionaryEditor e = editorFor(controlDict);
    e.set("endTime", "2.5");
    EXPECT_EQ(e.text(), replaced(controlDict, "endTime         0.5;", "endTime         2.5;"));
    e.set("functions.minMax.type", "probes");
    e.set("deltaT", "1e-5");
    e.set("rho", "[1 -3 0 0 0 0 0] 1000");
    std::string expected = replaced(controlDict, "endTime         0.5;", "endTime         2.5;");
    expected = replaced(expected, "type    fieldMinMax;", "type    probes;");
    expected = replaced(expected, "deltaT\t\t1e-4;", "deltaT\t\t1e-5;");
    expected = replaced(expected, "1100;", "1000;");
    EXPECT_EQ(e.text(), expected);
    EXPECT_DOUBLE_EQ(e.dictionary().getScalar("endTime"), 2.5);
    EXPECT_EQ(e.dictionary().subDict("functions").subDict("minMax").getWord("type"), "probes");
}

TEST(DictionaryEditor, ReplacingDictionariesAndEmptyValues)
{
    DictionaryEditor e = editorFor(controlDict);
    e.set("inline", "off");
    EXPECT_EQ(e.text(), replaced(controlDict, "inline { a 1; }", "inline off;"));
    e.set("inline", "{ scheme implicit; }");
    EXPECT_EQ(e.text(), replaced(controlDict, "inline { a 1; }", "inline { scheme implicit; };"));
    EXPECT_EQ(e.dictionary().subDict("inline").getWord("scheme"), "implicit");
    e.set("empty", "7");
    EXPECT_EQ(e.text(), replaced(replaced(controlDict, "inline { a 1; }", "inline { scheme implicit; };"), "empty;", "empty 7;"));
}

TEST(DictionaryEditor, CreatesEntriesAtTheEndOfTheInnermostExistingDictionary)
{
    DictionaryEditor e = editorFor(controlDict);
    e.set("functions.minMax.writeInterval", "10");
    EXPECT_EQ(e.text(), replaced(controlDict, "        type    fieldMinMax;\n    }",
                                 "        type    fieldMinMax;\n        writeInterval   10;\n    }"));
    e = editorFor(controlDict);
    e.set("inline.b", "(1 2)");
    EXPECT_EQ(e.text(), replaced(controlDict, "inline { a 1; }", "inline { a 1; b (1 2); }"));
    e = editorFor(controlDict);
    e.set("inline.sub.deeper.x", "1");
    EXPECT_EQ(e.text(), replaced(controlDict, "inline { a 1; }", "inline { a 1; sub { deeper { x 1; } } }"));
    EXPECT_DOUBLE_EQ(e.dictionary().subDict("inline").subDict("sub").subDict("deeper").getScalar("x"), 1);
}

TEST(DictionaryEditor, CreatesMissingSubDictionaries)
{
    DictionaryEditor e = editorFor(controlDict);
    e.set("functions.probes.fields", "(T U)");
    EXPECT_EQ(e.text(), replaced(controlDict, "        type    fieldMinMax;\n    }\n}",
                                 "        type    fieldMinMax;\n    }\n    probes\n    {\n        fields          (T U);\n    }\n}"));
    e = editorFor(controlDict);
    e.set("pRef.point", "(0 0 0)");
    EXPECT_EQ(e.text(), controlDict + "pRef\n{\n    point           (0 0 0);\n}\n");
    e = editorFor("a 1;");  // no final newline
    e.set("b", "2");
    EXPECT_EQ(e.text(), "a 1;\nb               2;\n");
    e = editorFor("");
    e.set("x.y", "on");
    EXPECT_EQ(e.text(), "x\n{\n    y               on;\n}\n");
}

TEST(DictionaryEditor, EntriesFromIncludesOrMacrosAreNotEditable)
{
    ScratchDir dir;
    dir.write("system/common", "shared 1;\n");
    const std::string text = "#include \"common\"\nbase { a 1; }\nderived { $base; b 2; }\ncopy $base;\n";
    const auto file = dir.write("system/controlDict", text);
    DictionaryEditor e(file, "system/controlDict");
    EXPECT_EQ(errorOf([&] { e.set("shared", "2"); }),
              "system/common:1:1: shared: not editable in this file: it is defined in the included file system/common");
    EXPECT_EQ(errorOf([&] { e.set("derived.a", "2"); }),
              "system/controlDict:2:8: derived.a: not editable in this file: it comes from the macro $base");
    EXPECT_EQ(errorOf([&] { e.set("copy.a", "2"); }),
              "system/controlDict:2:8: copy.a: not editable in this file: it comes from the macro $base");
    EXPECT_EQ(errorOf([&] { e.set("base.a.x", "2"); }),
              "system/controlDict:2:8: base.a: is not a dictionary, so base.a.x cannot be created in it");
    EXPECT_EQ(e.text(), text);
    // What is written here stays editable: a macro use is replaced as written.
    e.set("copy", "{ z 3; }");
    e.set("derived.b", "5");
    EXPECT_EQ(e.text(), "#include \"common\"\nbase { a 1; }\nderived { $base; b 5; }\ncopy { z 3; };\n");
}

TEST(DictionaryEditor, ADuplicateKeywordIsEditedWhereItTakesEffect)
{
    DictionaryEditor e = editorFor("a 1;\nb 2;\na 3;\n");
    e.set("a", "4");
    EXPECT_EQ(e.text(), "a 1;\nb 2;\na 4;\n");
    EXPECT_DOUBLE_EQ(e.dictionary().getScalar("a"), 4);
}

TEST(DictionaryEditor, AValueThatDoesNotParseChangesNothing)
{
    DictionaryEditor e = editorFor(controlDict);
    EXPECT_EQ(errorOf([&] { e.set("endTime", "(1 2"); }),
              "system/controlDict:12:17: endTime: '(' opened here is never closed (reached ';' at line 12)");
    EXPECT_EQ(e.text(), controlDict);
    EXPECT_EQ(errorOf([&] { e.set("endTime..x", "1"); }), "invalid entry path 'endTime..x' (expected a.b.c)");
}

TEST(DictionaryEditor, WriteReplacesTheFileAtomically)
{
    ScratchDir dir;
    const auto file = dir.write("system/controlDict", controlDict);
    std::filesystem::permissions(file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                           std::filesystem::perms::group_read);
    DictionaryEditor e(file, "system/controlDict");
    e.set("endTime", "1");
    e.write();
    EXPECT_EQ(readAll(file), replaced(controlDict, "0.5;", "1;"));
    EXPECT_EQ(std::filesystem::status(file).permissions() & std::filesystem::perms::all,
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write | std::filesystem::perms::group_read);
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(file.parent_path())) ++files;
    EXPECT_EQ(files, 1);  // no temporary left behind
}

}  // namespace
}  // namespace spherule
