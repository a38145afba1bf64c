// Every error kind of the dictionary reader, with its exact location, and a truncation /
// mutation fuzz asserting that only spherule::Error is ever thrown.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "DictionaryTestHelpers.hpp"
#include "io/Dictionary.hpp"

namespace spherule {
namespace {

using test::errorOf;
using test::ScratchDir;

std::string parseError(const std::string& text) { return errorOf([&] { Dictionary::parse(text, "f"); }); }

TEST(DictionaryErrors, MissingSemicolonIsReportedAtTheEntryThatLacksIt)
{
    EXPECT_EQ(parseError("startFrom startTime;\nendTime 0.5\ndeltaT 1e-4;\n"),
              "f:2:12: endTime: missing ';' at the end of the entry");
    EXPECT_EQ(parseError("a 1; // fine\nb (1 2) // no semicolon\n\n\nc 3;\n"),
              "f:2:8: b: missing ';' at the end of the entry");
    EXPECT_EQ(parseError("s\n{\n    x 1\n}\n"), "f:3:8: s.x: missing ';' at the end of the entry");
    EXPECT_EQ(parseError("a 1\nb { c 2; }\n"), "f:1:4: a: missing ';' at the end of the entry");
    EXPECT_EQ(parseError("a 1;\nb 2"), "f:2:4: b: missing ';' at the end of the entry");
    EXPECT_EQ(parseError("s { a }\n"), "f:1:5: s.a: missing value and ';' after the keyword");
    EXPECT_EQ(parseError("a 1\n#include \"x\"\n"), "f:1:4: a: missing ';' at the end of the entry");
    EXPECT_EQ(parseError("d { x 1; }\ncopy $d\nnext 1;\n"), "f:2:8: copy: missing ';' at the end of the entry");
}

TEST(DictionaryErrors, MultiLineValuesAreNotMistakenForMissingSemicolons)
{
    const Dictionary d = Dictionary::parse(
        "startFrom\n    latestTime;\nlist\n(\n    a\n    b\n);\nrho [1 -3 0 0 0 0 0]\n    1100;\n", "f");
    EXPECT_EQ(d.getWord("startFrom"), "latestTime");
    EXPECT_EQ(d.getWordList("list"), (std::vector<std::string>{"a", "b"}));
    EXPECT_DOUBLE_EQ(d.getScalar("rho", dim::density), 1100);
}

TEST(DictionaryErrors, UnbalancedBracesAndParentheses)
{
    EXPECT_EQ(parseError("regions\n{\n    block { type box; }\n"),
              "f:2:1: regions: '{' opened here is never closed (reached the end of the file)");
    EXPECT_EQ(parseError("a\n{\n    b\n    {\n        c 1;\n    }\n"),
              "f:2:1: a: '{' opened here is never closed (reached the end of the file)");
    EXPECT_EQ(parseError("a 1;\n}\nb 2;\n"), "f:2:1: after a: unexpected '}' with no matching '{'");
    EXPECT_EQ(parseError("s { a 1; } }\n"), "f:1:12: after s: unexpected '}' with no matching '{'");
    EXPECT_EQ(parseError("g (0 0 1;\n"), "f:1:3: g: '(' opened here is never closed (reached ';' at line 1)");
    EXPECT_EQ(parseError("s\n{\n    g ((0 1) (2 3);\n}\n"),
              "f:3:7: s.g: '(' opened here is never closed (reached ';' at line 3)");
    EXPECT_EQ(parseError("s { g (0 0 1 }\n"), "f:1:7: s.g: '(' opened here is never closed (reached '}' at line 1)");
    EXPECT_EQ(parseError("g (0 0\n"), "f:1:3: g: '(' opened here is never closed (reached the end of the file)");
    EXPECT_EQ(parseError("g 0 0);\n"), "f:1:6: g: unexpected ')' with no matching '('");
    EXPECT_EQ(parseError("g (0 0];\n"), "f:1:7: g: ']' does not match the '(' at line 1");
    EXPECT_EQ(parseError("(a b);\n"), "f:1:1: expected a keyword, found '('");
    EXPECT_EQ(parseError("l ( { a 1; } );\n"), "f:1:5: l: a dictionary '{' cannot appear inside a list");
}

TEST(DictionaryErrors, UnterminatedStringOrComment)
{
    EXPECT_EQ(parseError("a 1;\nT \"300 + x;\nb 2;\n"),
              "f:2:3: T: unterminated string: the line ends inside the quotes (end a line with '\\' to continue it)");
    EXPECT_EQ(parseError("T \"300"), "f:1:3: T: unterminated string: the file ends inside the quotes");
    EXPECT_EQ(parseError("a 1;\n/* open\nb 2;\n"), "f:2:1: after a: unterminated comment: '/*' has no closing '*/'");
    EXPECT_EQ(parseError("s { a 1; /* x }\n"), "f:1:10: s: unterminated comment: '/*' has no closing '*/'");
    EXPECT_EQ(parseError("a ${b;\n"), "f:1:3: a: unterminated '${': no closing '}'");
}

TEST(DictionaryErrors, UndefinedMacro)
{
    EXPECT_EQ(parseError("a 1;\ns\n{\n    b $nope;\n}\n"), "f:4:7: s.b: undefined macro $nope");
    EXPECT_EQ(parseError("s { x 1; }\nb $s.y;\n"), "f:2:3: b: undefined macro $s.y");
    EXPECT_EQ(parseError("b $..x;\n"), "f:1:3: b: $..x: there is no enclosing dictionary that far up");
    EXPECT_EQ(parseError("later $a;\na 1;\n"), "f:1:7: later: undefined macro $a");
    EXPECT_EQ(parseError("a 1;\ns { $a; }\n"),
              "f:2:5: s: $a is not a dictionary: only a dictionary macro can stand alone as an entry");
    EXPECT_EQ(parseError("d { x 1; }\nv ($d 1);\n"),
              "f:2:4: v: $d is a dictionary: it can only be the whole value (keyword $d;)");
}

TEST(DictionaryErrors, IncludeLoopAndMissingIncludeFile)
{
    ScratchDir dir;
    dir.write("system/a", "x 1;\n#include \"b\"\n");
    dir.write("system/b", "y 1;\n\n#include \"a\"\n");
    EXPECT_EQ(errorOf([&] { Dictionary::read(dir.path() / "system/a", "system/a"); }),
              "system/b:3:1: after y: include loop: system/a -> system/b -> system/a");
    dir.write("system/self", "s {\n#include \"self\"\n}\n");
    EXPECT_EQ(errorOf([&] { Dictionary::read(dir.path() / "system/self", "system/self"); }),
              "system/self:2:1: s: include loop: system/self -> system/self");

    dir.write("system/c", "x 1;\ny 2;\n#include \"missingFile\"\n");
    const std::string missing = errorOf([&] { Dictionary::read(dir.path() / "system/c", "system/c"); });
    EXPECT_EQ(missing.rfind("system/c:3:1: after y: cannot open include file \"missingFile\" (looked for ", 0), 0u) << missing;
    EXPECT_EQ(errorOf([&] { Dictionary::read(dir.path() / "system/nothing", "system/nothing"); }).rfind(
                  "system/nothing: cannot open file ", 0),
              0u);
    EXPECT_EQ(parseError("#include notQuoted\n"), "f:1:10: #include expects a quoted file name, found 'notQuoted'");
}

TEST(DictionaryErrors, UnsupportedDirectives)
{
    EXPECT_EQ(parseError("a 1;\n#includeEtc \"caseDicts/setConstraintTypes\"\n"),
              "f:2:1: after a: unsupported directive '#includeEtc'");
    EXPECT_EQ(parseError("s { #remove a }\n"), "f:1:5: s: unsupported directive '#remove'");
    EXPECT_EQ(parseError("a #calc \"1 + 2\";\n"), "f:1:3: a: unsupported directive '#calc' inside a value");
}

TEST(DictionaryErrors, CountedListCountMismatch)
{
    EXPECT_EQ(parseError("a 1;\nl 3(1 2);\n"), "f:2:3: l: counted list declares 3 elements but has 2");
    EXPECT_EQ(parseError("l 2((1 2) 2(1 2 3));\n"), "f:1:11: l: counted list declares 2 elements but has 3");
    EXPECT_EQ(parseError("l 1((1 2) (3));\n"), "f:1:3: l: counted list declares 1 elements but has 2");
    EXPECT_EQ(parseError("x 1; l 3($x (2) 3);\n"), "");
}

TEST(DictionaryErrors, CountedListWithANegativeCount)
{
    EXPECT_EQ(parseError("a 1;\nl -3(1 2 3);\n"), "f:2:3: l: counted list with the negative count -3 (a count is 0 or more)");
    EXPECT_EQ(parseError("s { l (1 -2 (3 4)); }\n"),
              "f:1:10: s.l: counted list with the negative count -2 (a count is 0 or more)");
    EXPECT_EQ(parseError("l (-3 (1 2 3));\n").empty(), false);
    EXPECT_EQ(parseError("l (-3 1 2);\n"), "");  // a negative number not before a list is a value
}

// At the top of a file no entry encloses the error: it names the entry just read instead.
TEST(DictionaryErrors, ErrorsBetweenTopLevelEntriesNameThePreviousEntry)
{
    const std::pair<const char*, const char*> cases[] = {
        {"FoamFile { version 2.0; }\nheatTransfer { scheme explicit; }\n}\n",
         "f:3:1: after heatTransfer: unexpected '}' with no matching '{'"},
        {"a 1;\n(b 2);\n", "f:2:1: after a: expected a keyword, found '('"},
        {"a 1;\n$a;\n", "f:2:1: after a: $a is not a dictionary: only a dictionary macro can stand alone as an entry"},
        {"a 1;\n\"open\n",
         "f:2:1: after a: unterminated string: the line ends inside the quotes (end a line with '\\' to continue it)"},
        {"}\n", "f:1:1: unexpected '}' with no matching '{'"},  // before the first entry: nothing to name
    };
    for (const auto& [text, expected] : cases) EXPECT_EQ(parseError(text), expected) << text;
}

// A runaway token is echoed cut to 60 characters with its length, not whole.
TEST(DictionaryErrors, LongTokensAreAbbreviatedInMessages)
{
    const std::string token(1000000, 'a');
    const std::string message = errorOf([&] {
        Dictionary::parse("kernel " + token + ";\n", "f").getChoice("kernel", {"quintic", "cubic"});
    });
    EXPECT_EQ(message, "f:1:8: kernel: invalid choice '" + std::string(60, 'a') +
                           "... (1000000 characters)', expected one of: quintic cubic");
    const std::string keyword = errorOf([&] { Dictionary::parse(token + " (1;\n", "f"); });
    EXPECT_LT(keyword.size(), 400u) << keyword.substr(0, 400);
    const std::string number = errorOf([&] { Dictionary::parse("n " + token + ";\n", "f").getScalar("n"); });
    EXPECT_LT(number.size(), 400u) << number.substr(0, 400);
}

TEST(DictionaryErrors, ValueOfTheWrongKind)
{
    const Dictionary d = Dictionary::parse(
        "endTime abc;\nn 2.5;\nsw maybe;\nv (1 2 3 4);\nw (1 2);\nextra 1 2;\nlist (1 a);\nempty ;\n"
        "s { x 1; }\nbig 99999999999999999999;\nword (a);\n",
        "f");
    EXPECT_EQ(errorOf([&] { d.getScalar("endTime"); }), "f:1:9: endTime: expected a number, found 'abc'");
    EXPECT_EQ(errorOf([&] { d.getInt("n"); }), "f:2:3: n: expected an integer, found '2.5'");
    EXPECT_EQ(errorOf([&] { d.getSwitch("sw"); }),
              "f:3:4: sw: expected a switch (on/off, yes/no, true/false), found 'maybe'");
    EXPECT_EQ(errorOf([&] { d.getVector("v"); }), "f:4:3: v: expected a vector of 2 or 3 components, found 4");
    EXPECT_EQ(errorOf([&] { d.getVector("endTime"); }), "f:1:9: endTime: expected a vector (x y z), found 'abc'");
    EXPECT_EQ(errorOf([&] { d.getScalar("extra"); }), "f:6:9: extra: unexpected '2' after the number");
    EXPECT_EQ(errorOf([&] { d.getScalarList("list"); }), "f:7:9: list: expected a number, found 'a'");
    EXPECT_EQ(errorOf([&] { d.getScalar("empty"); }), "f:8:1: empty: expected a number, found no value");
    EXPECT_EQ(errorOf([&] { d.getScalar("s"); }), "f:9:1: s: expected a value, found a sub-dictionary");
    EXPECT_EQ(errorOf([&] { d.subDict("n"); }), "f:2:3: n: expected a sub-dictionary { ... }, found '2.5'");
    EXPECT_EQ(errorOf([&] { d.getInt("big"); }), "f:10:5: big: integer '99999999999999999999' is out of range");
    EXPECT_EQ(errorOf([&] { d.getWord("word"); }), "f:11:6: word: expected a word, found '('");
    EXPECT_EQ(errorOf([&] { d.getExpression("word"); }),
              "f:11:6: word: expected a number or a quoted expression, found '('");
}

TEST(DictionaryErrors, DimensionSetMismatch)
{
    const Dictionary d = Dictionary::parse(
        "rho [0 1 0 0 0 0 0] 1100;\nmu mu [1 -1 -1 0 0 0 0] 1e-3;\nk [1 1 -3 -1 0 0] 1;\ng [0 1 -1 0 0 0 0] (0 0 -9.81);\n"
        "bad [0 x 0 0 0 0 0] 1;\n",
        "f");
    EXPECT_EQ(errorOf([&] { d.getScalar("rho", dim::density); }),
              "f:1:5: rho: dimensions [0 1 0 0 0 0 0] do not match the expected [1 -3 0 0 0 0 0] (kg/m^3)");
    EXPECT_EQ(errorOf([&] { d.getScalar("mu", dim::density); }),
              "f:2:7: mu: dimensions [1 -1 -1 0 0 0 0] do not match the expected [1 -3 0 0 0 0 0] (kg/m^3)");
    EXPECT_DOUBLE_EQ(d.getScalar("mu", dim::dynamicViscosity), 1e-3);
    EXPECT_EQ(errorOf([&] { d.getScalar("mu", dim::conductivity); }),
              "f:2:7: mu: dimensions [1 -1 -1 0 0 0 0] do not match the expected [1 1 -3 -1 0 0 0] (kg m/(s^3 K))");
    EXPECT_EQ(errorOf([&] { d.getScalar("k", dim::conductivity); }),
              "f:3:3: k: a dimension set has 7 exponents [kg m s K mol A cd], found 6");
    EXPECT_EQ(errorOf([&] { d.getVector("g", dim::acceleration); }),
              "f:4:3: g: dimensions [0 1 -1 0 0 0 0] do not match the expected [0 1 -2 0 0 0 0] (m/s^2)");
    EXPECT_EQ(errorOf([&] { d.getScalar("bad"); }), "f:5:8: bad: expected a dimension exponent, found 'x'");
    EXPECT_EQ(errorOf([&] { d.getScalar("rho", dim::none); }),
              "f:1:5: rho: dimensions [0 1 0 0 0 0 0] do not match the expected [0 0 0 0 0 0 0] (dimensionless)");
}

TEST(DictionaryErrors, MissingRequiredEntryIsLocatedAtTheDictionary)
{
    const Dictionary d = Dictionary::parse("a 1;\n\nsphSchemes\n{\n    timeStep { cfl 0.25; }\n}\n", "system/sphSchemes");
    EXPECT_EQ(errorOf([&] { d.getScalar("endTime"); }), "system/sphSchemes:1: endTime: missing required entry");
    const Dictionary& timeStep = d.subDict("sphSchemes").subDict("timeStep");
    EXPECT_EQ(errorOf([&] { timeStep.getScalar("force"); }),
              "system/sphSchemes:5:5: sphSchemes.timeStep.force: missing required entry");
    EXPECT_EQ(errorOf([&] { d.subDict("nothing"); }), "system/sphSchemes:1: nothing: missing required entry");
    EXPECT_EQ(errorOf([&] { d.where("nothing"); }), "system/sphSchemes:1: nothing: missing required entry");
    EXPECT_EQ(errorOf([&] { d.tokens("nothing"); }), "system/sphSchemes:1: nothing: missing required entry");
}

TEST(DictionaryErrors, UnknownKeywordSuggestsTheNearestAllowedOne)
{
    const std::vector<std::string> allowed{"startFrom", "startTime", "endTime", "deltaT", "writeInterval"};
    const Dictionary d = Dictionary::parse(
        "FoamFile { object controlDict; }\nstartFrom startTime;\nendTime 1;\ndeltaT 1;\n", "system/controlDict");
    EXPECT_NO_THROW(d.checkKeywords(allowed));  // the header is not a keyword of the file

    const auto check = [&](const std::string& text) {
        return errorOf([&] { Dictionary::parse(text, "system/controlDict").checkKeywords(allowed); });
    };
    EXPECT_EQ(check("startFrom startTime;\nendTme 0.5;\n"), "system/controlDict:2:1: endTme: unknown keyword (did you mean endTime?)");
    EXPECT_EQ(check("deltat 1;\n"), "system/controlDict:1:1: deltat: unknown keyword (did you mean deltaT?)");
    EXPECT_EQ(check("writeIntervall 1;\n"), "system/controlDict:1:1: writeIntervall: unknown keyword (did you mean writeInterval?)");
    EXPECT_EQ(check("endTiem 1;\n"), "system/controlDict:1:1: endTiem: unknown keyword (did you mean endTime?)");
    EXPECT_EQ(check("banana 1;\n"), "system/controlDict:1:1: banana: unknown keyword");
    EXPECT_EQ(check("s { x 1; }\n"), "system/controlDict:1:1: s: unknown keyword");
    const Dictionary nested = Dictionary::parse("ts\n{\n    cfll 1;\n}\n", "f");
    EXPECT_EQ(errorOf([&] { nested.subDict("ts").checkKeywords({"cfl", "force"}); }),
              "f:3:5: ts.cfll: unknown keyword (did you mean cfl?)");
}

TEST(DictionaryErrors, InvalidChoiceListsTheValidWords)
{
    const Dictionary d = Dictionary::parse("kernel quintik;\nsolver banana;\n", "system/sphSchemes");
    const std::vector<std::string> kernels{"quintic", "wendlandC2", "wendlandC4", "cubic"};
    EXPECT_EQ(errorOf([&] { d.getChoice("kernel", kernels); }),
              "system/sphSchemes:1:8: kernel: invalid choice 'quintik', expected one of: quintic wendlandC2 "
              "wendlandC4 cubic (did you mean quintic?)");
    EXPECT_EQ(errorOf([&] { d.getChoice("solver", {"CG", "BiCGSTAB"}); }),
              "system/sphSchemes:2:8: solver: invalid choice 'banana', expected one of: CG BiCGSTAB");
}

TEST(DictionaryErrors, ErrorHelperLocatesAtTheValueOrTheDictionary)
{
    const Dictionary d = Dictionary::parse("\n  spacing   -0.01;\ns { a 1; }\n", "system/particleDict");
    EXPECT_STREQ(d.error("spacing", "must be positive").what(), "system/particleDict:2:13: spacing: must be positive");
    EXPECT_STREQ(d.error("s", "odd").what(), "system/particleDict:3:1: s: odd");
    EXPECT_STREQ(d.error("lattice", "needed").what(), "system/particleDict:1: lattice: needed");
    EXPECT_STREQ(d.subDict("s").error("b", "needed").what(), "system/particleDict:3:1: s.b: needed");
}

TEST(DictionaryErrors, DeepNestingIsAnErrorNotACrash)
{
    std::string doubling = "m0 (1 1);\n";
    for (int i = 1; i <= 40; ++i) {
        // Appended piecewise: GCC 12 raises a false -Wrestrict on "m" + std::to_string(i).
        const std::string previous = std::to_string(i - 1);
        doubling += 'm';
        doubling += std::to_string(i);
        doubling += " ($m" + previous + " $m" + previous + ");\n";
    }
    EXPECT_EQ(parseError(doubling), "f:17:11: m16: value too large after expanding $m15");
    EXPECT_EQ(parseError("a " + std::string(100000, '(')), "f:1:1003: a: lists nested too deeply");
    std::string dicts;
    for (int i = 0; i < 200; ++i) dicts += "d {";
    EXPECT_EQ(parseError(dicts).find("dictionaries nested too deeply") != std::string::npos, true);
}

// A file using every construct; every truncation and many random mutations must either
// parse or throw spherule::Error: never crash, hang or throw anything else.
const char* const fuzzSeed = R"(FoamFile
{
    version     2.0;
    object      particleDict;
}
/* block comment */
spacing     0.01;           // dx (m)
lattice     cubic;
rho         [1 -3 0 0 0 0 0] 1100;
named       rho [1 -3 0 0 0 0 0] 1100;
counted     3(4 5 6);
nested      ((1 2) 2(3 4));
regions
{
    block { type box; min (0 0 0); max (1 1 0); phase solid; T 300; U (0 0 0); }
    ball  { $block; type sphere; radius $..spacing; T "300 + 50*x \"q\""; }
    drop  { type sphere; U ("-100*x" "100*y" "0"); r ${..ball.radius}; c $:counted; }
}
copy $regions.ball;
#include "included"
)";

// In memory: a display name with a directory makes #include relative to that directory.
void expectOnlySpheruleErrors(const std::string& text, const std::filesystem::path& file)
{
    try {
        const Dictionary d = Dictionary::parse(text, file.string());
        (void)d.expanded();
        for (const std::string& k : d.keys())
            if (!d.isDict(k)) (void)d.valueString(k);
    } catch (const Error&) {
    } catch (const std::exception& e) {
        ADD_FAILURE() << "non-spherule exception " << e.what() << " for input:\n" << text;
    } catch (...) {
        ADD_FAILURE() << "unknown exception for input:\n" << text;
    }
}

TEST(DictionaryErrors, FuzzTruncationsAndMutationsThrowOnlySpheruleErrors)
{
    ScratchDir dir;
    dir.write("included", "inc 1;\n");
    const std::string seed = fuzzSeed;
    const auto file = dir.path() / "particleDict";
    ASSERT_EQ(errorOf([&] { EXPECT_DOUBLE_EQ(Dictionary::parse(seed, file.string()).getScalar("inc"), 1); }), "");

    int failures = 0;
    for (std::size_t n = 0; n < seed.size(); ++n) {
        const std::string text = seed.substr(0, n);
        expectOnlySpheruleErrors(text, file);
        if (::testing::Test::HasFailure() && ++failures > 3) return;
    }
    std::mt19937 random(12345);
    const std::string alphabet = "(){}[];\"$#/*\\ \n.:0123456789abc-";
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = seed;
        const int edits = 1 + static_cast<int>(random() % 4);
        for (int k = 0; k < edits; ++k) {
            const std::size_t at = random() % (text.size() + 1);
            const char c = alphabet[random() % alphabet.size()];
            switch (random() % 3) {
            case 0: text.insert(at, 1, c); break;
            case 1: if (at < text.size()) text.erase(at, 1); break;
            default: if (at < text.size()) text[at] = c; break;
            }
        }
        expectOnlySpheruleErrors(text, file);
        if (::testing::Test::HasFailure() && ++failures > 3) return;
    }
}

}  // namespace
}  // namespace spherule
