// The spheruleDict utility, run as a user runs it (CASES.md "Dictionary syntax").
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>

#include "DictionaryTestHelpers.hpp"

namespace spherule {
namespace {

using test::readAll;
using test::ScratchDir;

struct ToolRun {
    int status = -1;
    std::string out;
    std::string err;
};

std::string shellQuoted(const std::string& s)
{
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs spheruleDict in `dir` with `arguments`, capturing stdout, stderr and the exit status.
ToolRun spheruleDict(const std::filesystem::path& dir, const std::vector<std::string>& arguments)
{
    const auto errFile = dir / ".stderr";
    std::string command = "cd " + shellQuoted(dir.string()) + " && " + shellQuoted(SPHERULE_DICT_EXE);
    for (const std::string& a : arguments) command += " " + shellQuoted(a);
    command += " 2>" + shellQuoted(errFile.string());
    ToolRun run;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return run;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
    const int status = ::pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.err = readAll(errFile);
    std::filesystem::remove(errFile);
    return run;
}

const std::string particleDict =
    "FoamFile\n{\n    version 2.0;\n    object particleDict;\n}\n"
    "spacing     0.01;   // dx (m)\n"
    "rho         [1 -3 0 0 0 0 0] 1100;\n"
    "counted     3(4 5 6);\n"
    "name        \"300 + 50*x\";\n"
    "regions\n{\n    block { type box; min (0 0 0); max (1 1 0); h $..spacing; }\n}\n";

TEST(SpheruleDict, EntryPrintsOnlyTheValueAsWritten)
{
    ScratchDir dir;
    dir.write("case/system/particleDict", particleDict);
    const auto c = dir.path() / "case";
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-entry", "spacing"}).out, "0.01\n");
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-entry", "rho"}).out, "[1 -3 0 0 0 0 0] 1100\n");
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-entry", "counted"}).out, "3 (4 5 6)\n");
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-entry", "name"}).out, "\"300 + 50*x\"\n");
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-entry", "regions.block.min"}).out, "(0 0 0)\n");
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-entry", "regions/block/h", "-value"}).out, "0.01\n");
    const ToolRun block = spheruleDict(c, {"system/particleDict", "-entry", "regions.block"});
    EXPECT_EQ(block.status, 0);
    EXPECT_EQ(block.err, "");
    EXPECT_EQ(block.out, "type            box;\nmin             (0 0 0);\nmax             (1 1 0);\nh               0.01;\n");
    EXPECT_EQ(spheruleDict(c, {"system/particleDict", "-keywords"}).out, "spacing\nrho\ncounted\nname\nregions\n");
}

TEST(SpheruleDict, SetReplacesOrCreatesKeepingOtherBytes)
{
    ScratchDir dir;
    const auto file = dir.write("case/system/particleDict", particleDict);
    ToolRun r = spheruleDict(dir.path(), {"-case", "case", "system/particleDict", "-entry", "spacing", "-set", "0.005"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    std::string expected = particleDict;
    expected.replace(expected.find("0.01;"), 4, "0.005");
    EXPECT_EQ(readAll(file), expected);
    r = spheruleDict(dir.path(), {"-case", "case", "system/particleDict", "-entry", "regions.ball.radius", "-set", "0.2"});
    EXPECT_EQ(r.status, 0);
    expected.replace(expected.find("h $..spacing; }\n}"), 17,
                     "h $..spacing; }\n    ball\n    {\n        radius          0.2;\n    }\n}");
    EXPECT_EQ(readAll(file), expected);
    EXPECT_EQ(spheruleDict(dir.path() / "case", {"system/particleDict", "-entry", "regions.block.h"}).out, "0.005\n");
}

TEST(SpheruleDict, ExpandPrintsTheWholeFileExpanded)
{
    ScratchDir dir;
    dir.write("system/common", "T0 300;\n");
    dir.write("system/d", "#include \"common\"\ns { T $T0; }\n");
    const ToolRun r = spheruleDict(dir.path(), {"system/d", "-expand"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "T0              300;\n\ns\n{\n    T               300;\n}\n");
}

TEST(SpheruleDict, ErrorsAreOneLineOnStderrWithStatusOne)
{
    ScratchDir dir;
    dir.write("case/system/controlDict", "startFrom startTime;\nendTime 0.5\ndeltaT 1e-4;\n");
    dir.write("case/system/ok", "a 1;\n");
    const auto c = dir.path();
    ToolRun r = spheruleDict(c, {"-case", "case", "system/controlDict", "-entry", "endTime"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "system/controlDict:2:12: endTime: missing ';' at the end of the entry\n");
    r = spheruleDict(c, {"-case", "case", "system/ok", "-entry", "b.c"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "system/ok:1: b.c: no such entry\n");
    r = spheruleDict(c, {"case/system/ok", "-entry", "a", "-set", "(1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "case/system/ok:1:3: a: '(' opened here is never closed (reached ';' at line 1)\n");
    EXPECT_EQ(readAll(c / "case/system/ok"), "a 1;\n");  // nothing written
    r = spheruleDict(c, {"case/system/ok", "-set", "1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "spheruleDict: -set needs -entry (see -help)\n");
    r = spheruleDict(c, {"missing", "-entry", "a"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("missing: cannot open file ", 0), 0u) << r.err;
    EXPECT_EQ(spheruleDict(c, {"case/system/ok", "-bogus"}).err, "spheruleDict: unknown option '-bogus' (see -help)\n");
}

TEST(SpheruleDict, HelpPrintsUsage)
{
    ScratchDir dir;
    const ToolRun r = spheruleDict(dir.path(), {"-help"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.rfind("Usage: spheruleDict FILE [OPTIONS]\n", 0), 0u);
    EXPECT_NE(r.out.find("-entry"), std::string::npos);
    EXPECT_NE(r.out.find("-set"), std::string::npos);
    EXPECT_NE(r.out.find("-expand"), std::string::npos);
    EXPECT_NE(r.out.find("-case"), std::string::npos);
}

}  // namespace
}  // namespace spherule
