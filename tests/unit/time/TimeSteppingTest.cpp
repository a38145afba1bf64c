#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "TimeTestSupport.hpp"
#include "core/Error.hpp"

namespace spherule {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

struct RunRecord {
    std::vector<double> times;
    std::vector<double> steps;
    std::vector<double> writes;
    std::vector<std::string> limits;
};

// Steps until the end with a fixed stability limit.
RunRecord runToEnd(Time& time, double limit)
{
    RunRecord run;
    while (time.running()) {
        run.steps.push_back(time.chooseDeltaT(limit, "cfl"));
        run.limits.push_back(time.limitName());
        time.advance();
        run.times.push_back(time.value());
        if (time.writeTime()) run.writes.push_back(time.value());
        if (run.steps.size() > 1000000) break;
    }
    return run;
}

void expectEveryWriteTimeHitExactly(double limit, long long stepsPerInterval)
{
    SCOPED_TRACE("limit " + std::to_string(limit));
    Time time(testing::controls(1.0, limit, 0.01));
    const RunRecord run = runToEnd(time, limit);

    ASSERT_EQ(run.writes.size(), 100u);
    for (std::size_t k = 0; k < run.writes.size(); ++k)
        EXPECT_EQ(run.writes[k], 0.0 + static_cast<double>(k + 1) * 0.01) << "write " << k + 1;
    EXPECT_EQ(time.value(), 1.0);
    EXPECT_EQ(time.timeIndex(), 100 * stepsPerInterval);
    for (double dt : run.steps) {
        EXPECT_LE(dt, limit * (1 + 1e-6));
        EXPECT_GE(dt, 0.5 * limit);  // no sliver: never below half the limit
    }
}

TEST(TimeStepping, EveryWriteTimeIsHitExactly)
{
    // ceil(0.01 / 3e-4) = 34 and ceil(0.01 / 9.7e-5) = 104 steps per write interval.
    expectEveryWriteTimeHitExactly(3e-4, 34);
    expectEveryWriteTimeHitExactly(9.7e-5, 104);  // 10400 steps
}

TEST(TimeStepping, WriteNamesAreTheIntervalMultiples)
{
    Time time(testing::controls(0.1, 3e-4, 0.01));
    std::vector<std::string> names;
    while (time.running()) {
        time.chooseDeltaT(3e-4, "cfl");
        time.advance();
        if (time.writeTime()) {
            names.push_back(time.timeName());
            time.recordWrite();
        }
    }
    const std::vector<std::string> expected{"0.01", "0.02", "0.03", "0.04", "0.05",
                                            "0.06", "0.07", "0.08", "0.09", "0.1"};
    EXPECT_EQ(names, expected);
}

TEST(TimeStepping, VaryingLimitStillHitsEveryWriteTime)
{
    Time time(testing::controls(0.5, 1e-4, 0.01));
    std::vector<double> writes;
    double previous = 1e-4;
    long long steps = 0;
    while (time.running()) {
        const double limit = 3e-4 * (1 + 0.6 * std::sin(0.37 * static_cast<double>(steps)));
        const double dt = time.chooseDeltaT(limit, "cfl");
        EXPECT_LE(dt, std::min(limit, 1.2 * previous) * (1 + 1e-6));
        EXPECT_GE(dt, 1e-3 * limit);
        previous = dt;
        time.advance();
        ++steps;
        if (time.writeTime()) writes.push_back(time.value());
    }
    ASSERT_EQ(writes.size(), 50u);
    for (std::size_t k = 0; k < writes.size(); ++k) EXPECT_EQ(writes[k], static_cast<double>(k + 1) * 0.01);
}

TEST(TimeStepping, GrowthIsLimited)
{
    TimeControls c = testing::controls(10, 1e-5, 5);
    Time time(c);
    EXPECT_EQ(time.chooseDeltaT(1e-3, "cfl"), 1e-5);  // the first step: deltaT
    EXPECT_EQ(time.limitName(), "deltaT");
    time.advance();
    double previous = time.deltaT();
    int growthSteps = 0;
    for (int i = 0; i < 40; ++i) {
        const double dt = time.chooseDeltaT(1e-3, "cfl");
        if (time.limitName() == "growth") {
            ++growthSteps;
            EXPECT_LE(dt, 1.2 * previous * (1 + 1e-6));
            EXPECT_GT(dt, 1.2 * previous * (1 - 1e-3));  // shortened by a hair to fit the write time
        } else {
            EXPECT_EQ(time.limitName(), "cfl");
            EXPECT_GT(dt, 1e-3 * (1 - 1e-3));
        }
        time.advance();
        previous = dt;
    }
    // 1e-5 * 1.2^n reaches 1e-3 after ceil(log(100) / log(1.2)) = 26 steps.
    EXPECT_EQ(growthSteps, 25);
    EXPECT_EQ(time.boundName(), "cfl");
}

TEST(TimeStepping, MaxDeltaTCaps)
{
    TimeControls c = testing::controls(1, 1e-3, 1);
    c.maxDeltaT = 2e-3;
    Time time(c);
    time.chooseDeltaT(infinity, "none");
    time.advance();
    for (int i = 0; i < 20; ++i) {
        const double dt = time.chooseDeltaT(1, "cfl");
        EXPECT_LE(dt, 2e-3);
        time.advance();
    }
    time.chooseDeltaT(1, "cfl");
    EXPECT_EQ(time.limitName(), "maxDeltaT");
    EXPECT_EQ(time.bound(), 2e-3);
}

TEST(TimeStepping, LandsOnEndTimeWithoutSliver)
{
    TimeControls c = testing::controls(0.0123, 1e-3, 1000);
    c.writeControl = WriteControl::timeStep;
    Time time(c);
    const RunRecord run = runToEnd(time, 1e-3);
    EXPECT_EQ(time.value(), 0.0123);
    EXPECT_EQ(run.steps.size(), 13u);  // ceil(12.3)
    for (double dt : run.steps) EXPECT_GE(dt, 0.5e-3);
    ASSERT_EQ(run.writes.size(), 1u);  // only the final time
    EXPECT_EQ(run.writes.back(), 0.0123);
    EXPECT_EQ(time.stopReason(), "endTime");
    EXPECT_THROW(time.chooseDeltaT(1e-3, "cfl"), Error);
}

TEST(TimeStepping, WriteTimeNearEndTimeMergesIntoIt)
{
    // 3 * 0.1 = 0.30000000000000004: the last write time is endTime 0.3 itself.
    Time time(testing::controls(0.3, 0.1, 0.1));
    const RunRecord run = runToEnd(time, 0.1);
    ASSERT_EQ(run.times.size(), 3u);
    EXPECT_EQ(run.times.back(), 0.3);
    EXPECT_EQ(run.writes.size(), 3u);
    EXPECT_EQ(time.timeName(), "0.3");
}

TEST(TimeStepping, TimeStepWriteControl)
{
    TimeControls c = testing::controls(1, 1e-3, 7);
    c.writeControl = WriteControl::timeStep;
    c.adjustTimeStep = false;
    Time time(c);
    std::vector<long long> writeIndices;
    while (time.running()) {
        time.chooseDeltaT(1, "cfl");
        time.advance();
        if (time.writeTime()) writeIndices.push_back(time.timeIndex());
    }
    EXPECT_EQ(time.timeIndex(), 1000);
    EXPECT_EQ(time.value(), 1.0);
    ASSERT_EQ(writeIndices.size(), 143u);  // 142 multiples of 7 below 1000, and the end
    EXPECT_EQ(writeIndices.front(), 7);
    EXPECT_EQ(writeIndices[141], 994);
    EXPECT_EQ(writeIndices.back(), 1000);
}

TEST(TimeStepping, FixedStepLandsOnEndTime)
{
    TimeControls c = testing::controls(0.0105, 1e-3, 0.002);
    c.adjustTimeStep = false;
    Time time(c);
    std::vector<long long> writeIndices;
    std::vector<double> steps;
    bool warned = false;
    while (time.running()) {
        steps.push_back(time.chooseDeltaT(5e-4, "cfl"));
        warned = warned || time.exceedsStabilityLimit();
        time.advance();
        if (time.writeTime()) writeIndices.push_back(time.timeIndex());
    }
    EXPECT_TRUE(warned);
    ASSERT_EQ(steps.size(), 11u);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(steps[i], 1e-3);
    EXPECT_NEAR(steps.back(), 5e-4, 1e-15);
    EXPECT_EQ(time.value(), 0.0105);
    // runTime rule: the step nearest each multiple of 0.002, then the final time.
    EXPECT_EQ(writeIndices, (std::vector<long long>{2, 4, 6, 8, 10, 11}));
}

TEST(TimeStepping, FixedStepSumsToEndTimeExactly)
{
    TimeControls c = testing::controls(1, 1e-3, 0.1);
    c.adjustTimeStep = false;
    Time time(c);
    int writes = 0;
    while (time.running()) {
        time.chooseDeltaT(1, "cfl");
        EXPECT_FALSE(time.exceedsStabilityLimit());
        time.advance();
        writes += time.writeTime();
    }
    EXPECT_EQ(time.timeIndex(), 1000);  // the summing drift leaves no extra sliver step
    EXPECT_EQ(time.value(), 1.0);
    EXPECT_EQ(writes, 10);
}

TEST(TimeStepping, StepIsChosenBeforeAdvancing)
{
    Time time(testing::controls(1, 1e-3, 0.1));
    EXPECT_THROW(time.advance(), Error);
    EXPECT_THROW(time.chooseDeltaT(0, "cfl"), Error);
    EXPECT_THROW(time.chooseDeltaT(std::nan(""), "cfl"), Error);
    // Choosing twice is the same choice.
    EXPECT_EQ(time.chooseDeltaT(1e-3, "cfl"), time.chooseDeltaT(1e-3, "cfl"));
    time.advance();
    EXPECT_EQ(time.timeIndex(), 1);
    EXPECT_EQ(time.deltaT0(), 1e-3);
}

}  // namespace
}  // namespace spherule
