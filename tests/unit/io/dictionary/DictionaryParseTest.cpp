// Parsing each construct of CASES.md "Dictionary syntax", macro scoping, includes, layout.
#include <gtest/gtest.h>


#include "DictionaryTestHelpers.hpp"
#include "io/Dictionary.hpp"

namespace spherule {
namespace {

using test::ScratchDir;

TEST(DictionaryParse, HeaderEntriesAndKeysInFileOrder)
{
    const Dictionary d = Dictionary::parse(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    object controlDict;\n}\n"
        "startFrom startTime;\nendTime 0.5;\ntimePrecision 6;\nwriteFormat \"ascii\";\n",
        "system/controlDict");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"startFrom", "endTime", "timePrecision", "writeFormat"}));
    EXPECT_TRUE(d.isDict("FoamFile"));
    EXPECT_EQ(d.subDict("FoamFile").getWord("object"), "controlDict");
    EXPECT_EQ(d.getWord("startFrom"), "startTime");
    EXPECT_DOUBLE_EQ(d.getScalar("endTime"), 0.5);
    EXPECT_EQ(d.getInt("timePrecision"), 6);
    EXPECT_EQ(d.getWord("writeFormat"), "ascii");  // a quoted string serves as a word
    EXPECT_EQ(d.where("endTime").str(), "system/controlDict:8:1");
    EXPECT_EQ(d.path(), "");
}

TEST(DictionaryParse, SubDictionariesCarryPathsAndLocations)
{
    const Dictionary d = Dictionary::parse(
        "spacing 0.01;\nregions\n{\n    block { type box; min (0 0 0); max (1 1 0); T 300; }\n"
        "    ball\n    {\n        type sphere;\n        radius 0.2;\n    }\n}\n",
        "system/particleDict");
    ASSERT_TRUE(d.isDict("regions"));
    EXPECT_FALSE(d.isDict("spacing"));
    const Dictionary& regions = d.subDict("regions");
    EXPECT_EQ(regions.keys(), (std::vector<std::string>{"block", "ball"}));
    EXPECT_EQ(regions.path(), "regions");
    EXPECT_EQ(regions.subDict("ball").path(), "regions.ball");
    EXPECT_EQ(regions.subDict("ball").where().str(), "system/particleDict:5:5");
    EXPECT_EQ(regions.subDict("ball").where("radius").str(), "system/particleDict:8:9");
    const auto max = regions.subDict("block").getVector("max");
    EXPECT_EQ(max, (std::array<double, 3>{1, 1, 0}));
    EXPECT_DOUBLE_EQ(regions.subDict("ball").getScalar("radius"), 0.2);
}

TEST(DictionaryParse, ListsNestedListsCountedListsAndVectors)
{
    const Dictionary d = Dictionary::parse(
        "g (0 0 -9.81);\nplane (1 2);\nperiodic (x z);\ncounted 3(4 5 6);\nspaced 2 (7 8);\n"
        "nested ((1 2) (3 4));\nnestedCounted 2(2(1 2) (3));\nempty ();\nmixed (a \"b c\" 1.5);\n",
        "f");
    EXPECT_EQ(d.getVector("g"), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(d.getVector("plane"), (std::array<double, 3>{1, 2, 0}));
    EXPECT_EQ(d.getWordList("periodic"), (std::vector<std::string>{"x", "z"}));
    EXPECT_EQ(d.getScalarList("counted"), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(d.getScalarList("spaced"), (std::vector<double>{7, 8}));
    EXPECT_TRUE(d.getScalarList("empty").empty());
    EXPECT_EQ(d.valueString("g"), "(0 0 -9.81)");
    EXPECT_EQ(d.valueString("counted"), "3 (4 5 6)");
    EXPECT_EQ(d.valueString("nested"), "((1 2) (3 4))");
    EXPECT_EQ(d.valueString("nestedCounted"), "2 (2 (1 2) (3))");
    EXPECT_EQ(d.valueString("mixed"), "(a \"b c\" 1.5)");
    // Tokens: punctuation included, numbers parsed, integers flagged.
    const auto& t = d.tokens("counted");
    ASSERT_EQ(t.size(), 6u);
    EXPECT_EQ(t[0].kind, Token::Kind::number);
    EXPECT_TRUE(t[0].isInteger);
    EXPECT_EQ(t[1].kind, Token::Kind::punctuation);
    EXPECT_EQ(t[1].text, "(");
    EXPECT_EQ(t[2].where.str(), "f:4:11");
}

TEST(DictionaryParse, QuotedStringsWithEscapes)
{
    const Dictionary d = Dictionary::parse(
        "T \"300 + 50*x\";\nq \"say \\\"hi\\\"\";\nslash \"a\\\\b\";\nlong \"1 +\\\n2\";\n"
        "notComment \"// not /* a comment\";\nU (\"-100*x\" \"100*y\" \"0\");\nU0 (0 0 0);\n",
        "f");
    EXPECT_EQ(d.getExpression("T"), "300 + 50*x");
    EXPECT_EQ(d.getWord("q"), "say \"hi\"");
    EXPECT_EQ(d.getWord("slash"), "a\\\\b");  // OpenFOAM keeps other backslashes as written
    EXPECT_EQ(d.getWord("long"), "1 +\n2");    // backslash-newline continues the string
    EXPECT_EQ(d.getWord("notComment"), "// not /* a comment");
    EXPECT_EQ(d.getExpressionList("U"), (std::vector<std::string>{"-100*x", "100*y", "0"}));
    EXPECT_EQ(d.getExpressionList("U0"), (std::vector<std::string>{"0", "0", "0"}));
    EXPECT_EQ(d.valueString("q"), "\"say \\\"hi\\\"\"");
    EXPECT_EQ(d.getExpression("T"), Dictionary::parse("T " + d.valueString("T") + ";", "g").getExpression("T"));
}

TEST(DictionaryParse, CommentsOfBothKinds)
{
    const Dictionary d = Dictionary::parse(
        "/* block\n   comment */ a 1; // line comment\nb/*inline*/2;\nc 3;// touching\n"
        "/* a { b 1 } */\nd (1 /* in a list */ 2);\n",
        "f");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "d"}));
    EXPECT_DOUBLE_EQ(d.getScalar("b"), 2);
    EXPECT_DOUBLE_EQ(d.getScalar("c"), 3);
    EXPECT_EQ(d.getScalarList("d"), (std::vector<double>{1, 2}));
    EXPECT_EQ(d.where("b").line, 3);
}

TEST(DictionaryParse, Switches)
{
    const Dictionary d = Dictionary::parse(
        "a on; b off; c yes; d no; e true; f false; g { x 1; } h 2;", "f");
    EXPECT_TRUE(d.getSwitch("a"));
    EXPECT_FALSE(d.getSwitch("b"));
    EXPECT_TRUE(d.getSwitch("c"));
    EXPECT_FALSE(d.getSwitch("d"));
    EXPECT_TRUE(d.getSwitch("e"));
    EXPECT_FALSE(d.getSwitch("f"));
    EXPECT_TRUE(d.isSwitch("a"));
    EXPECT_FALSE(d.isSwitch("g"));
    EXPECT_FALSE(d.isSwitch("h"));
    EXPECT_FALSE(d.isSwitch("missing"));
    EXPECT_TRUE(d.getSwitchOr("missing", true));
    EXPECT_FALSE(d.getSwitchOr("b", true));
}

TEST(DictionaryParse, DimensionedScalarsAndVectors)
{
    const Dictionary d = Dictionary::parse(
        "rho [1 -3 0 0 0 0 0] 1100;\nnamed rho [1 -3 0 0 0 0 0] 1200;\nshort [0 2 -1 0 0] 1e-6;\n"
        "plain 1000;\ng [0 1 -2 0 0 0 0] (0 0 -9.81);\n",
        "f");
    EXPECT_DOUBLE_EQ(d.getScalar("rho", dim::density), 1100);
    EXPECT_DOUBLE_EQ(d.getScalar("named", dim::density), 1200);
    EXPECT_DOUBLE_EQ(d.getScalar("short", dim::make(0, 2, -1, 0)), 1e-6);
    EXPECT_DOUBLE_EQ(d.getScalar("plain", dim::density), 1000);
    EXPECT_DOUBLE_EQ(d.getScalar("rho"), 1100);  // dim::any: no check
    EXPECT_EQ(d.getVector("g", dim::acceleration), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(d.valueString("named"), "rho [1 -3 0 0 0 0 0] 1200");
    EXPECT_DOUBLE_EQ(d.getScalarOr("missing", 7, dim::density), 7);
}

TEST(DictionaryParse, DimensionsStr)
{
    EXPECT_EQ(dim::density.str(), "[1 -3 0 0 0 0 0]");
    EXPECT_EQ(dim::conductivity.str(), "[1 1 -3 -1 0 0 0]");
    EXPECT_EQ((Dimensions{{0, 0.5, 0, 0, 0, 0, 0}, false}).str(), "[0 0.5 0 0 0 0 0]");
}

TEST(DictionaryParse, MacrosLookInCurrentThenEnclosingScopes)
{
    const Dictionary d = Dictionary::parse(
        "T 300;\nk 1;\n"
        "solid { k 2; a $k; b $T; inner { c $k; d $..k; e $...k; f $:k; } }\n"
        "path $solid.inner.c;\nbraced ${solid.k};\nroot $:solid.k;\n"
        "list ($T 1 $k);\ncounted 2($T $k);\n",
        "f");
    const Dictionary& solid = d.subDict("solid");
    EXPECT_DOUBLE_EQ(solid.getScalar("a"), 2);  // current scope first
    EXPECT_DOUBLE_EQ(solid.getScalar("b"), 300);  // then the enclosing one
    const Dictionary& inner = solid.subDict("inner");
    EXPECT_DOUBLE_EQ(inner.getScalar("c"), 2);
    EXPECT_DOUBLE_EQ(inner.getScalar("d"), 2);  // $..k: from the parent, solid
    EXPECT_DOUBLE_EQ(inner.getScalar("e"), 1);  // $...k: two levels up
    EXPECT_DOUBLE_EQ(inner.getScalar("f"), 1);  // $:k: from the top
    EXPECT_DOUBLE_EQ(d.getScalar("path"), 2);
    EXPECT_DOUBLE_EQ(d.getScalar("braced"), 2);
    EXPECT_DOUBLE_EQ(d.getScalar("root"), 2);
    EXPECT_EQ(d.getScalarList("list"), (std::vector<double>{300, 1, 1}));
    EXPECT_EQ(d.getScalarList("counted"), (std::vector<double>{300, 1}));
}

TEST(DictionaryParse, MacroSeesOnlyEarlierEntries)
{
    const Dictionary d = Dictionary::parse("a 1;\nb $a;\na 2;\nc $a;\n", "f");
    EXPECT_DOUBLE_EQ(d.getScalar("b"), 1);
    EXPECT_DOUBLE_EQ(d.getScalar("c"), 2);
}

TEST(DictionaryParse, DictionaryMacroMergesOrCopies)
{
    const Dictionary d = Dictionary::parse(
        "inlet { type fixedValue; value 1; }\n"
        "outlet { $inlet; value 2; }\n"
        "wall $inlet;\n"
        "nested { deep { x 1; } }\nuse { $nested.deep; y 2; }\n",
        "f");
    const Dictionary& outlet = d.subDict("outlet");
    EXPECT_EQ(outlet.keys(), (std::vector<std::string>{"type", "value"}));
    EXPECT_EQ(outlet.getWord("type"), "fixedValue");
    EXPECT_DOUBLE_EQ(outlet.getScalar("value"), 2);  // the later entry overrides the merged one
    ASSERT_TRUE(d.isDict("wall"));
    EXPECT_EQ(d.subDict("wall").path(), "wall");
    EXPECT_DOUBLE_EQ(d.subDict("wall").getScalar("value"), 1);
    EXPECT_EQ(d.subDict("use").keys(), (std::vector<std::string>{"x", "y"}));
}

TEST(DictionaryParse, DuplicatesOverrideInPlaceAndDictionariesMerge)
{
    const Dictionary d = Dictionary::parse(
        "a 1;\nb 2;\na 3;\ns { x 1; y 2; }\ns { y 5; z 6; }\n", "f");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "s"}));
    EXPECT_DOUBLE_EQ(d.getScalar("a"), 3);
    EXPECT_EQ(d.where("a").line, 3);
    const Dictionary& s = d.subDict("s");
    EXPECT_EQ(s.keys(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_DOUBLE_EQ(s.getScalar("y"), 5);
}

TEST(DictionaryParse, IncludesAreRelativeToTheIncludingFile)
{
    ScratchDir dir;
    dir.write("case/constant/common", "rhoSolid 1000;\n#include \"more/deeper\"\n");
    dir.write("case/constant/more/deeper", "deep 7;\n");
    dir.write("case/system/block", "type box;\nrho $rhoSolid;\n");
    const auto file = dir.write("case/system/particleDict",
                                "#include \"../constant/common\"\n"
                                "regions { block { #include \"block\"\n T 300; } }\n"
                                "#includeIfPresent \"absent\"\nafter $deep;\n");
    const Dictionary d = Dictionary::read(file, "system/particleDict");
    EXPECT_DOUBLE_EQ(d.getScalar("rhoSolid"), 1000);
    EXPECT_DOUBLE_EQ(d.getScalar("deep"), 7);
    EXPECT_DOUBLE_EQ(d.getScalar("after"), 7);
    const Dictionary& block = d.subDict("regions").subDict("block");
    EXPECT_EQ(block.keys(), (std::vector<std::string>{"type", "rho", "T"}));
    EXPECT_DOUBLE_EQ(block.getScalar("rho"), 1000);  // a macro inside an include sees the includer's scope
    // Locations name included files relative to the displayed name of the includer.
    EXPECT_EQ(d.where("rhoSolid").str(), "constant/common:1:1");
    EXPECT_EQ(d.where("deep").str(), "constant/more/deeper:1:1");
    EXPECT_EQ(block.where("type").str(), "system/block:1:1");
}

TEST(DictionaryParse, ExpandedUsesOpenFoamLayout)
{
    const Dictionary d = Dictionary::parse(
        "FoamFile { version 2.0; object g; }\nbase 2;\nvalue (0 0 $base);\n"
        "solver { p { solver CG; tolerance 1e-8; } }\nempty;\nlongKeywordThatIsLong 1;\n",
        "f");
    EXPECT_EQ(d.expanded(),
              "FoamFile\n{\n    version         2.0;\n    object          g;\n}\n\n"
              "base            2;\n\n"
              "value           (0 0 2);\n\n"
              "solver\n{\n    p\n    {\n        solver          CG;\n        tolerance       1e-8;\n    }\n}\n\n"
              "empty;\n\n"
              "longKeywordThatIsLong 1;\n");
    EXPECT_EQ(d.subDict("solver").expanded(), "p\n{\n    solver          CG;\n    tolerance       1e-8;\n}\n");
    // The expansion reads back to the same dictionary.
    EXPECT_EQ(Dictionary::parse(d.expanded(), "g").expanded(), d.expanded());
}

TEST(DictionaryParse, ProgrammaticSet)
{
    Dictionary d = Dictionary::parse("a 1;\nb 2;\n", "f");
    d.set("a", "5");
    d.set("c", "(1 2 3)");
    d.set("s", "{ x on; y $b; }");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "s"}));
    EXPECT_DOUBLE_EQ(d.getScalar("a"), 5);
    EXPECT_EQ(d.getScalarList("c"), (std::vector<double>{1, 2, 3}));
    EXPECT_TRUE(d.subDict("s").getSwitch("x"));
    EXPECT_DOUBLE_EQ(d.subDict("s").getScalar("y"), 2);
    EXPECT_EQ(d.subDict("s").path(), "s");
    Dictionary empty;
    empty.set("kernel", "quintic");
    EXPECT_EQ(empty.getChoice("kernel", {"quintic", "cubic"}), "quintic");
}

TEST(DictionaryParse, OrVariantsAndCopies)
{
    const Dictionary d = Dictionary::parse("n 4; w quintic; s { x 1; }", "f");
    EXPECT_EQ(d.getIntOr("n", 1), 4);
    EXPECT_EQ(d.getIntOr("m", 1), 1);
    EXPECT_EQ(d.getWordOr("w", "cubic"), "quintic");
    EXPECT_EQ(d.getWordOr("v", "cubic"), "cubic");
    EXPECT_EQ(d.getChoiceOr("k", {"quintic", "cubic"}, "cubic"), "cubic");
    Dictionary copy = d;
    Dictionary moved = std::move(copy);
    Dictionary assigned;
    assigned = moved;
    EXPECT_DOUBLE_EQ(assigned.subDict("s").getScalar("x"), 1);
    EXPECT_EQ(assigned.keys(), d.keys());
}

// Timing belongs in benchmarks: this checks only that a large file parses correctly.
TEST(DictionaryParse, ThousandsOfLinesParse)
{
    std::string text;
    for (int i = 0; i < 5000; ++i)
        text += "entry" + std::to_string(i) + " { a " + std::to_string(i) + "; b (1 2 3); c $a; }\n";
    const Dictionary d = Dictionary::parse(text, "big");
    ASSERT_EQ(d.keys().size(), 5000u);
    EXPECT_DOUBLE_EQ(d.subDict("entry4999").getScalar("c"), 4999);
}

}  // namespace
}  // namespace spherule
