// Time: stopAt, run-time modification, purgeWrite and restart.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "TimeTestSupport.hpp"
#include "core/Error.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;

using testing::stepOnce;
using testing::TempDir;
using testing::touch;

// --- stopAt and run-time modification -------------------------------------------------

TEST(TimeRunControl, StopAtWriteNowFromRereadWritesThisStepAndStops)
{
    const TimeControls c = testing::controls(1, 1e-3, 0.1);
    Time time(c);
    for (int i = 0; i < 5; ++i) stepOnce(time);
    EXPECT_FALSE(time.writeTime());

    TimeControls updated = c;
    updated.stopAt = StopAt::writeNow;
    const auto messages = time.applyModified(updated);
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_EQ(messages[0], "stopAt endTime -> writeNow");
    EXPECT_TRUE(time.writeTime());
    EXPECT_FALSE(time.running());
    EXPECT_EQ(time.stopReason(), "stopAt writeNow");
    EXPECT_EQ(time.timeIndex(), 5);
}

TEST(TimeRunControl, StopAtWriteNowFromTheStartRunsOneStep)
{
    TimeControls c = testing::controls(1, 1e-3, 0.1);
    c.stopAt = StopAt::writeNow;
    Time time(c);
    EXPECT_TRUE(time.running());
    stepOnce(time);
    EXPECT_TRUE(time.writeTime());
    EXPECT_FALSE(time.running());
}

TEST(TimeRunControl, NoWriteNowAndNextWrite)
{
    const TimeControls c = testing::controls(1, 1e-3, 0.01);
    {
        Time time(c);
        stepOnce(time);
        TimeControls updated = c;
        updated.stopAt = StopAt::noWriteNow;
        time.applyModified(updated);
        EXPECT_FALSE(time.running());
        EXPECT_FALSE(time.writeTime());
    }
    {
        Time time(c);
        stepOnce(time);
        TimeControls updated = c;
        updated.stopAt = StopAt::nextWrite;
        time.applyModified(updated);
        int steps = 1;
        while (time.running()) {
            stepOnce(time);
            ++steps;
        }
        EXPECT_EQ(steps, 10);
        EXPECT_EQ(time.value(), 0.01);
        EXPECT_TRUE(time.writeTime());
        EXPECT_EQ(time.stopReason(), "stopAt nextWrite");
    }
}

TEST(TimeRunControl, EndTimeAndWriteIntervalChangesApply)
{
    const TimeControls c = testing::controls(0.01, 1e-3, 0.005);
    Time time(c);
    for (int i = 0; i < 3; ++i) stepOnce(time);

    TimeControls updated = c;
    updated.endTime = 0.02;
    updated.writeInterval = 0.004;
    updated.maxDeltaT = 5e-4;
    updated.timePrecision = 8;
    const auto messages = time.applyModified(updated);
    EXPECT_EQ(messages, (std::vector<std::string>{"endTime 0.01 -> 0.02", "writeInterval 0.005 -> 0.004",
                                                  "maxDeltaT 1e+300 -> 0.0005",
                                                  "timePrecision changed: ignored until the next start"}));
    std::vector<double> writes;
    while (time.running()) {
        EXPECT_LE(time.chooseDeltaT(1e-3, "cfl"), 5e-4 * (1 + 1e-6));  // a landing step may exceed by 1e-6
        time.advance();
        if (time.writeTime()) writes.push_back(time.value());
    }
    EXPECT_EQ(time.value(), 0.02);
    EXPECT_EQ(writes, (std::vector<double>{0.004, 0.008, 3 * 0.004, 4 * 0.004, 0.02}));
    EXPECT_EQ(time.controls().timePrecision, 6);
}

TEST(TimeRunControl, EndTimeBelowTheCurrentTimeEndsTheRunHereWritten)
{
    const TimeControls c = testing::controls(1, 1e-3, 0.1);
    Time time(c);
    for (int i = 0; i < 5; ++i) stepOnce(time);
    const double now = time.value();
    TimeControls updated = c;
    updated.endTime = 0.002;
    time.applyModified(updated);
    EXPECT_FALSE(time.running());
    EXPECT_TRUE(time.writeTime());
    EXPECT_EQ(time.value(), now);
}

TEST(TimeRunControl, ReadIfModifiedWatchesTheFile)
{
    TempDir dir("watch");
    const fs::path controlDict = dir.path() / "controlDict";
    touch(controlDict, "endTime 1;");
    const TimeControls c = testing::controls(1, 1e-3, 0.1);
    Time time(c);
    time.setFileCheckInterval(std::chrono::seconds(0));
    int rereads = 0;
    TimeControls onDisk = c;
    const auto reread = [&] {
        ++rereads;
        return onDisk;
    };

    EXPECT_TRUE(time.readIfModified(controlDict, reread).empty());  // the baseline
    stepOnce(time);
    EXPECT_TRUE(time.readIfModified(controlDict, reread).empty());
    EXPECT_EQ(rereads, 0);

    onDisk.stopAt = StopAt::writeNow;
    touch(controlDict, "endTime 1; stopAt writeNow;");
    fs::last_write_time(controlDict, fs::last_write_time(controlDict) + std::chrono::seconds(2));
    stepOnce(time);
    const auto messages = time.readIfModified(controlDict, reread);
    EXPECT_EQ(rereads, 1);
    EXPECT_EQ(messages, (std::vector<std::string>{"stopAt endTime -> writeNow"}));
    EXPECT_TRUE(time.writeTime());
    EXPECT_FALSE(time.running());
    EXPECT_TRUE(time.readIfModified(controlDict, reread).empty());
    EXPECT_EQ(rereads, 1);
}

TEST(TimeRunControl, ReadIfModifiedChecksAtMostOncePerInterval)
{
    TempDir dir("throttle");
    const fs::path controlDict = dir.path() / "controlDict";
    touch(controlDict);
    Time time(testing::controls(1, 1e-3, 0.1));
    time.setFileCheckInterval(std::chrono::hours(1));
    int rereads = 0;
    const auto reread = [&] {
        ++rereads;
        return time.controls();
    };
    time.readIfModified(controlDict, reread);
    fs::last_write_time(controlDict, fs::last_write_time(controlDict) + std::chrono::seconds(2));
    time.readIfModified(controlDict, reread);
    EXPECT_EQ(rereads, 0);
    time.setFileCheckInterval(std::chrono::seconds(0));
    time.readIfModified(controlDict, reread);
    EXPECT_EQ(rereads, 1);
}

TEST(TimeRunControl, FailedRereadKeepsTheSettings)
{
    TempDir dir("badreread");
    const fs::path controlDict = dir.path() / "controlDict";
    touch(controlDict);
    Time time(testing::controls(1, 1e-3, 0.1));
    time.setFileCheckInterval(std::chrono::seconds(0));
    const auto reread = []() -> TimeControls {
        throw Error(SourceLocation{"system/controlDict", 3, 0}, "endTme", "unknown keyword (did you mean endTime?)");
    };
    time.readIfModified(controlDict, reread);
    fs::last_write_time(controlDict, fs::last_write_time(controlDict) + std::chrono::seconds(2));
    const auto messages = time.readIfModified(controlDict, reread);
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_NE(messages[0].find("settings kept: system/controlDict:3: endTme: unknown keyword"), std::string::npos);
    EXPECT_TRUE(time.running());
    EXPECT_EQ(time.controls().endTime, 1);
}

TEST(TimeRunControl, NotWatchedWithoutRunTimeModifiable)
{
    TempDir dir("unwatched");
    const fs::path controlDict = dir.path() / "controlDict";
    touch(controlDict);
    TimeControls c = testing::controls(1, 1e-3, 0.1);
    c.runTimeModifiable = false;
    Time time(c);
    time.setFileCheckInterval(std::chrono::seconds(0));
    int rereads = 0;
    const auto reread = [&] {
        ++rereads;
        return c;
    };
    time.readIfModified(controlDict, reread);
    fs::last_write_time(controlDict, fs::last_write_time(controlDict) + std::chrono::seconds(2));
    time.readIfModified(controlDict, reread);
    EXPECT_EQ(rereads, 0);
}

TEST(TimeRunControl, LogInterval)
{
    TimeControls c = testing::controls(1, 1e-3, 0.1);
    c.logInterval = 4;
    Time time(c);
    std::vector<long long> logged;
    for (int i = 0; i < 9; ++i) {
        stepOnce(time);
        if (time.logTime()) logged.push_back(time.timeIndex());
    }
    EXPECT_EQ(logged, (std::vector<long long>{4, 8}));
}

// --- purgeWrite ------------------------------------------------------------------------

TEST(TimeDirectories, PurgeWriteKeepsTheNewest)
{
    const std::vector<fs::path> written{"0.01", "0.02", "0.03", "0.04"};
    TimeControls c = testing::controls(1, 1e-3, 0.01);
    EXPECT_TRUE(Time(c).timeDirsToPurge(written).empty());
    c.purgeWrite = 2;
    EXPECT_EQ(Time(c).timeDirsToPurge(written), (std::vector<fs::path>{"0.01", "0.02"}));
    c.purgeWrite = 4;
    EXPECT_TRUE(Time(c).timeDirsToPurge(written).empty());
    c.purgeWrite = 1;
    EXPECT_EQ(Time(c).timeDirsToPurge(written).size(), 3u);
}

// --- restart ---------------------------------------------------------------------------

struct Step {
    double time;
    long long index;
    double deltaT;
    bool write;
    bool operator==(const Step&) const = default;
};

// A stability limit that depends on the state only, as the physics' does.
double limitAt(double t) { return 2.3e-4 * (1 + 0.4 * std::sin(700 * t)); }

std::vector<Step> runFrom(Time& time, long long stopAtIndex = -1)
{
    std::vector<Step> steps;
    while (time.running() && time.timeIndex() != stopAtIndex) {
        time.chooseDeltaT(limitAt(time.value()), "cfl");
        time.advance();
        steps.push_back({time.value(), time.timeIndex(), time.deltaT(), time.writeTime()});
    }
    return steps;
}

void expectRestartEquivalent(const TimeControls& c, bool restartAtWrite)
{
    Time uninterrupted(c);
    const std::vector<Step> reference = runFrom(uninterrupted);

    // The first run stops at the 37th write (or at an arbitrary step, as a signal would).
    Time first(c);
    long long stopIndex = 1234;
    if (restartAtWrite) {
        int writes = 0;
        for (const Step& s : reference)
            if (s.write && ++writes == 37) stopIndex = s.index;
    }
    runFrom(first, stopIndex);
    ASSERT_EQ(first.timeIndex(), stopIndex);

    TimeControls restartControls = c;
    restartControls.startFrom = StartFrom::latestTime;
    Time restarted(restartControls);
    restarted.restore(first.value(), first.timeIndex(), first.deltaT(), first.deltaT0());
    const std::vector<Step> continued = runFrom(restarted);

    const std::vector<Step> expected(reference.begin() + stopIndex, reference.end());
    ASSERT_EQ(continued.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) ASSERT_EQ(continued[i], expected[i]) << "step " << i;
}

TEST(TimeRestart, ContinuesWithTheSameStepsAdjustable)
{
    const TimeControls c = testing::controls(0.6, 1e-4, 0.01);
    expectRestartEquivalent(c, true);
    expectRestartEquivalent(c, false);
}

TEST(TimeRestart, ContinuesWithTheSameStepsFixedRunTime)
{
    TimeControls c = testing::controls(0.6, 2e-4, 0.01);
    c.adjustTimeStep = false;
    expectRestartEquivalent(c, true);
    expectRestartEquivalent(c, false);
}

TEST(TimeRestart, ContinuesWithTheSameStepsTimeStepControl)
{
    TimeControls c = testing::controls(0.6, 1e-4, 50);
    c.writeControl = WriteControl::timeStep;
    expectRestartEquivalent(c, true);
}

TEST(TimeRestart, IndexZeroIsAFreshStart)
{
    const TimeControls c = testing::controls(1, 1e-4, 0.01);
    Time time(c);
    time.restore(0, 0, 0, 0);
    EXPECT_EQ(time.chooseDeltaT(1, "cfl"), 1e-4);
    EXPECT_EQ(time.limitName(), "deltaT");
}

}  // namespace
}  // namespace spherule
