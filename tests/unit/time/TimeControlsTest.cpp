// io/TimeControls: the settings' checks, and readTimeControls on real controlDict text.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "TimeTestSupport.hpp"
#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "io/TimeControls.hpp"

namespace spherule {
namespace {

TimeControls read(const std::string& text) { return readTimeControls(Dictionary::parse(text, "system/controlDict")); }

// The error readTimeControls throws for `text`.
Error errorOf(const std::string& text)
{
    try {
        read(text);
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return Error("none");
}

TEST(TimeControlsValidation, ReportsEachBadSetting)
{
    const auto firstProblem = [](const TimeControls& c) {
        const auto problems = c.problems();
        return problems.empty() ? std::string() : problems.front().first;
    };
    EXPECT_EQ(firstProblem(testing::controls(1, 1e-3, 0.1)), "");
    EXPECT_EQ(firstProblem(testing::controls(1, -1e-3, 0.1)), "deltaT");
    EXPECT_EQ(firstProblem(testing::controls(1, 1e-3, 0)), "writeInterval");
    TimeControls c = testing::controls(1, 1e-3, 0.1);
    c.startTime = 2;
    EXPECT_EQ(firstProblem(c), "endTime");
    c = testing::controls(1, 1e-3, 2.5);
    c.writeControl = WriteControl::timeStep;
    EXPECT_EQ(firstProblem(c), "writeInterval");
    c = testing::controls(1, 1e-3, 0.1);
    c.maxDeltaT = 0;
    EXPECT_EQ(firstProblem(c), "maxDeltaT");
    c = testing::controls(1, 1e-3, 0.1);
    c.purgeWrite = -1;
    EXPECT_EQ(firstProblem(c), "purgeWrite");
    c = testing::controls(1, 1e-3, 0.1);
    c.logInterval = 0;
    EXPECT_EQ(firstProblem(c), "logInterval");
    c = testing::controls(1, 1e-3, 0.1);
    c.timePrecision = 0;
    EXPECT_EQ(firstProblem(c), "timePrecision");

    try {
        Time time(testing::controls(1, -1e-3, 0.1));
        FAIL() << "negative deltaT accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.entry(), "deltaT");
        EXPECT_EQ(std::string(e.what()), "deltaT: must be positive, got -0.001");
    }
}

TEST(ReadTimeControls, OpenFoamStyleFilePasses)
{
    const TimeControls c = read(R"(FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
application     spherule;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         0.5;
deltaT          1e-4;
writeControl    adjustableRunTime;
writeInterval   0.01;
purgeWrite      3;
writeFormat     ascii;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   7;
runTimeModifiable true;
adjustTimeStep  yes;
maxDeltaT       1e-2;
logInterval     10;
functions
{
    minMax { type fieldMinMax; writeControl timeStep; writeInterval 10; }
}
)");
    EXPECT_EQ(c.application, "spherule");
    EXPECT_EQ(c.startFrom, StartFrom::latestTime);
    EXPECT_EQ(c.startTime, 0);
    EXPECT_EQ(c.stopAt, StopAt::endTime);
    EXPECT_EQ(c.endTime, 0.5);
    EXPECT_EQ(c.deltaT, 1e-4);
    EXPECT_EQ(c.writeControl, WriteControl::adjustableRunTime);
    EXPECT_EQ(c.writeInterval, 0.01);
    EXPECT_EQ(c.purgeWrite, 3);
    EXPECT_EQ(c.writeFormat, WriteFormat::ascii);
    EXPECT_EQ(c.writePrecision, 8);
    EXPECT_FALSE(c.writeCompression);
    EXPECT_EQ(c.timeFormat, TimeFormat::general);
    EXPECT_EQ(c.timePrecision, 7);
    EXPECT_TRUE(c.runTimeModifiable);
    EXPECT_TRUE(c.adjustTimeStep);
    EXPECT_EQ(c.maxDeltaT, 1e-2);
    EXPECT_EQ(c.logInterval, 10);
}

TEST(ReadTimeControls, Defaults)
{
    const TimeControls c = read("endTime 1; deltaT 1e-3; writeInterval 0.1;");
    const TimeControls defaults;
    EXPECT_EQ(c.startFrom, defaults.startFrom);
    EXPECT_EQ(c.startTime, 0);
    EXPECT_EQ(c.stopAt, StopAt::endTime);
    EXPECT_TRUE(c.adjustTimeStep);
    EXPECT_EQ(c.maxDeltaT, defaults.maxDeltaT);
    EXPECT_EQ(c.writeControl, WriteControl::adjustableRunTime);
    EXPECT_EQ(c.purgeWrite, 0);
    EXPECT_EQ(c.timePrecision, 6);
    EXPECT_EQ(c.writeFormat, WriteFormat::binary);
    EXPECT_TRUE(c.runTimeModifiable);
    EXPECT_EQ(c.logInterval, 1);
}

TEST(ReadTimeControls, OtherChoices)
{
    const TimeControls c = read("endTime 1; deltaT 1e-3; writeInterval 20; writeControl timeStep;"
                                " stopAt nextWrite; writeCompression compressed; timeFormat fixed;");
    EXPECT_EQ(c.writeControl, WriteControl::timeStep);
    EXPECT_EQ(c.writeInterval, 20);
    EXPECT_EQ(c.stopAt, StopAt::nextWrite);
    EXPECT_TRUE(c.writeCompression);
    EXPECT_EQ(c.timeFormat, TimeFormat::fixed);
    EXPECT_EQ(read("endTime 1; deltaT 1e-3; writeInterval 1; writeControl runTime;").writeControl,
              WriteControl::runTime);
}

TEST(ReadTimeControls, DescribeReadsBack)
{
    TimeControls c = read("application spherule; endTime 0.25; deltaT 3e-5; writeInterval 0.005;"
                          " maxDeltaT 1e-3; purgeWrite 2; stopAt writeNow;");
    const TimeControls again = read(describe(c));
    EXPECT_EQ(again.endTime, c.endTime);
    EXPECT_EQ(again.deltaT, c.deltaT);
    EXPECT_EQ(again.writeInterval, c.writeInterval);
    EXPECT_EQ(again.maxDeltaT, c.maxDeltaT);
    EXPECT_EQ(again.purgeWrite, 2);
    EXPECT_EQ(again.stopAt, StopAt::writeNow);
    EXPECT_EQ(again.application, "spherule");
    EXPECT_EQ(read(describe(read("endTime 1; deltaT 1e-3; writeInterval 0.1;"))).maxDeltaT, TimeControls{}.maxDeltaT);
}

TEST(ReadTimeControls, UnknownKeywordFirstWithSuggestion)
{
    const Error e = errorOf("deltaT 1e-3;\nendTme 1;\n");  // endTime missing too: the typo comes first
    EXPECT_EQ(e.entry(), "endTme");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(e.message().find("did you mean endTime?"), std::string::npos) << e.what();
}

TEST(ReadTimeControls, RequiredEntries)
{
    for (const char* key : {"endTime", "deltaT", "writeInterval"}) {
        std::string text = "endTime 1;\ndeltaT 1e-3;\nwriteInterval 0.1;\n";
        const auto at = text.find(key);
        text.erase(at, text.find('\n', at) - at + 1);
        const Error e = errorOf(text);
        EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
}

TEST(ReadTimeControls, InvalidValuesAreLocated)
{
    Error e = errorOf("endTime 1;\ndeltaT -1e-3;\nwriteInterval 0.1;\n");
    EXPECT_EQ(e.entry(), "deltaT");
    EXPECT_EQ(e.where().file, "system/controlDict");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.message(), "must be positive, got -0.001");

    e = errorOf("startTime 2;\nendTime 1;\ndeltaT 1e-3;\nwriteInterval 0.1;\n");
    EXPECT_EQ(e.entry(), "endTime");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.message(), "endTime 1 is before startTime 2");

    e = errorOf("endTime 1;\ndeltaT 1e-3;\nwriteInterval 0;\n");
    EXPECT_EQ(e.entry(), "writeInterval");
    EXPECT_EQ(e.where().line, 3);

    e = errorOf("endTime 1;\ndeltaT 1e-3;\nwriteControl timeStep;\nwriteInterval 2.5;\n");
    EXPECT_EQ(e.entry(), "writeInterval");
    EXPECT_EQ(e.where().line, 4);

    e = errorOf("endTime 1;\ndeltaT 1e-3;\nwriteInterval 0.1;\nwriteControl clockTime;\n");
    EXPECT_EQ(e.entry(), "writeControl");
    EXPECT_EQ(e.where().line, 4);

    e = errorOf("endTime 1;\ndeltaT 1e-3;\nwriteInterval 0.1;\npurgeWrite -2;\n");
    EXPECT_EQ(e.entry(), "purgeWrite");
    EXPECT_EQ(e.where().line, 4);
}

TEST(ReadTimeControls, DimensionsChecked)
{
    EXPECT_EQ(read("endTime [0 0 1 0 0 0 0] 2; deltaT 1e-3; writeInterval 0.1;").endTime, 2);
    const Error e = errorOf("endTime [0 1 0 0 0 0 0] 2; deltaT 1e-3; writeInterval 0.1;");
    EXPECT_EQ(e.entry(), "endTime");
}

TEST(ReadTimeControls, StopAtWriteNowThroughTheFile)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("spherule_time_dict_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "controlDict";
    std::ofstream(file) << "endTime 1;\ndeltaT 1e-3;\nwriteInterval 0.1;\n";

    const auto reread = [&] { return readTimeControls(Dictionary::read(file, "system/controlDict")); };
    Time time(reread());
    time.setFileCheckInterval(std::chrono::seconds(0));
    time.readIfModified(file, reread);
    for (int i = 0; i < 3; ++i) {
        time.chooseDeltaT(1e-3, "cfl");
        time.advance();
        EXPECT_TRUE(time.readIfModified(file, reread).empty());
    }
    std::ofstream(file) << "endTime 1;\ndeltaT 1e-3;\nwriteInterval 0.1;\nstopAt writeNow;\n";
    fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(2));
    time.chooseDeltaT(1e-3, "cfl");
    time.advance();
    EXPECT_EQ(time.readIfModified(file, reread), (std::vector<std::string>{"stopAt endTime -> writeNow"}));
    EXPECT_TRUE(time.writeTime());
    EXPECT_FALSE(time.running());
    EXPECT_EQ(time.timeIndex(), 4);
    fs::remove_all(dir);
}

// An output count beyond maxOutputTimes is found when the controlDict is read, before the run
// writes anything; writeControl timeStep counts steps, not times.
TEST(ReadTimeControls, TooManyOutputTimesIsAnError)
{
    const Error e = errorOf("endTime 2;\ndeltaT 1e-3;\nwriteInterval 1e-300;\n");
    EXPECT_EQ(e.entry(), "writeInterval");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.message().find("2e+300 output times"), std::string::npos) << e.what();
    EXPECT_NO_THROW(read("endTime 1;\ndeltaT 1e-3;\nwriteInterval 1e-7;\n"));  // exactly 1e7
    EXPECT_NO_THROW(read("endTime 1;\ndeltaT 1e-3;\nwriteInterval 1;\nwriteControl timeStep;\n"));
}

TEST(ReadTimeControls, CollapseReferenceIsMaxDeltaTWhereItCapsTheStep)
{
    EXPECT_EQ(collapseReferenceDeltaT(read("endTime 1; deltaT 1e-3; writeInterval 0.1; maxDeltaT 0.01;")), 0.01);
    EXPECT_EQ(collapseReferenceDeltaT(read("endTime 1; deltaT 1e-3; writeInterval 0.1;")), 1e-3);
    EXPECT_EQ(collapseReferenceDeltaT(read("endTime 1; deltaT 1e-3; writeInterval 0.1; maxDeltaT 0.01;"
                                           " adjustTimeStep no;")),
              1e-3);
}

}  // namespace
}  // namespace spherule
