// SettingsTable (io/SettingsTable.hpp): one table drives reading, defaults, choices, range
// checks, the unknown-keyword check, the log's option line and the markdown of CASES.md.
#include <gtest/gtest.h>

#include "io/SettingsTable.hpp"

namespace spherule {
namespace {

enum class Scheme { implicit, explicitEuler };

struct Options {
    Scheme scheme = Scheme::implicit;
    bool shifting = false;
    double alpha = 0.25;
    int maxIter = 100;
    std::optional<double> cutoff;
    std::array<double, 3> g{0, 0, -9.81};
};

const SettingsTable<Options>& table()
{
    static const SettingsTable<Options> t =
        SettingsTable<Options>("demo", "constant/demoProperties", "A table for the tests.")
            .choice("scheme", &Options::scheme, Choices<Scheme>{{"implicit", Scheme::implicit}, {"explicit", Scheme::explicitEuler}},
                    "time integration")
            .switchSetting("shifting", &Options::shifting, "particle shifting")
            .scalar("alpha", &Options::alpha, dim::none, "-", range::closed(0, 1, "(a fraction)"), "relaxation")
            .integer("maxIter", &Options::maxIter, range::atLeast(1), "most iterations")
            .shownIf([](const Options& o) { return o.scheme == Scheme::explicitEuler; })
            .scalar("cutoff", &Options::cutoff, dim::length, "m", range::positive(), "pair cutoff")
            .defaultText("the kernel support")
            .vector("g", &Options::g, dim::acceleration, "m/s^2", "gravity")
            .notLogged();
    return t;
}

Options read(const std::string& text)
{
    Options o;
    table().read(Dictionary::parse(text, "constant/demoProperties"), o);
    return o;
}

std::string errorOf(const std::string& text)
{
    try {
        read(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(SettingsTable, AbsentEntriesKeepTheirDefaults)
{
    const Options o = read("");
    EXPECT_EQ(o.scheme, Scheme::implicit);
    EXPECT_FALSE(o.shifting);
    EXPECT_EQ(o.alpha, 0.25);
    EXPECT_EQ(o.maxIter, 100);
    EXPECT_FALSE(o.cutoff);
}

TEST(SettingsTable, ReadsTypedValues)
{
    const Options o = read("scheme explicit;\nshifting on;\nalpha [0 0 0 0 0 0 0] 0.5;\nmaxIter 7;\ncutoff 0.1;\ng (1 2 3);\n");
    EXPECT_EQ(o.scheme, Scheme::explicitEuler);
    EXPECT_TRUE(o.shifting);
    EXPECT_EQ(o.alpha, 0.5);
    EXPECT_EQ(o.maxIter, 7);
    ASSERT_TRUE(o.cutoff);
    EXPECT_EQ(*o.cutoff, 0.1);
    EXPECT_EQ(o.g[2], 3.0);
}

TEST(SettingsTable, ChoicesAreCheckedWithSuggestion)
{
    EXPECT_EQ(errorOf("scheme explict;\n"), "constant/demoProperties:1:8: scheme: invalid choice 'explict', expected one "
                                             "of: implicit explicit (did you mean explicit?)");
}

TEST(SettingsTable, RangeErrorsNameTheRuleAndTheValue)
{
    EXPECT_EQ(errorOf("alpha 2;\n"), "constant/demoProperties:1:7: alpha: must lie in [0, 1], got 2 (a fraction)");
    EXPECT_EQ(errorOf("maxIter 0;\n"), "constant/demoProperties:1:9: maxIter: must be at least 1, got 0");
    EXPECT_EQ(errorOf("cutoff -1;\n"), "constant/demoProperties:1:8: cutoff: must be positive, got -1");
    EXPECT_EQ(errorOf("maxIter 99999999999;\n"), "constant/demoProperties:1:9: maxIter: must be at most 2147483647");
    EXPECT_NE(errorOf("cutoff [0 0 1 0 0 0 0] 1;\n").find("cutoff: dimensions"), std::string::npos);
}

TEST(SettingsTable, UnknownKeysAreCheckedFirstWithSuggestion)
{
    EXPECT_EQ(errorOf("alpha 2;\nshiftng on;\n"),
              "constant/demoProperties:2:1: shiftng: unknown keyword (did you mean shifting?)");
    EXPECT_EQ(errorOf("banana 1;\n"), "constant/demoProperties:1:1: banana: unknown keyword");
    Options o;
    EXPECT_NO_THROW(table().read(Dictionary::parse("extra 1;\n", "f"), o, {"extra"}));
}

TEST(SettingsTable, RequiredEntriesAreErrorsWhenAbsent)
{
    struct Required {
        double rho = 0;
    };
    const auto t = SettingsTable<Required>("r", "f", "")
                       .scalar("rho", &Required::rho, dim::density, "kg/m^3", range::positive(), "density")
                       .required("missing required entry: the density");
    Required r;
    try {
        t.read(Dictionary::parse("", "constant/r"), r);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "constant/r:1: rho: missing required entry: the density");
    }
}

TEST(SettingsTable, OptionLineShowsTheLoggedEntries)
{
    Options o;
    EXPECT_EQ(table().optionLine(o), "{ scheme implicit; shifting off; alpha 0.25; cutoff none; }");
    o.scheme = Scheme::explicitEuler;
    o.cutoff = 0.125;
    EXPECT_EQ(table().optionLine(o), "{ scheme explicit; shifting off; alpha 0.25; maxIter 100; cutoff 0.125; }");
    EXPECT_EQ(resolvedLine("demo", table().optionLine(Options{})),
              "  demo                 { scheme implicit; shifting off; alpha 0.25; cutoff none; }\n");
}

TEST(SettingsTable, MarkdownListsEveryEntry)
{
    EXPECT_EQ(table().markdown(),
              "| entry | type | values | default | description |\n"
              "|---|---|---|---|---|\n"
              "| `scheme` | choice | `implicit`, `explicit` | implicit | time integration |\n"
              "| `shifting` | switch | - | off | particle shifting |\n"
              "| `alpha` | scalar | [0, 1] | 0.25 | relaxation |\n"
              "| `maxIter` | integer | >= 1 | 100 | most iterations |\n"
              "| `cutoff` | scalar | m, > 0 | the kernel support | pair cutoff |\n"
              "| `g` | vector | m/s^2 | (0 0 -9.81) | gravity |\n");
}

}  // namespace
}  // namespace spherule
