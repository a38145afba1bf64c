// core/StopSignals: SIGINT/SIGTERM as a written last step of the clock.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>

#include "TimeTestSupport.hpp"
#include "core/StopSignals.hpp"

namespace spherule {
namespace {

using testing::stepOnce;

TEST(TimeSignalsDeathTest, FirstSignalStopsWrittenSecondTerminates)
{
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const auto run = [] {
        installStopSignalHandlers();
        Time time(testing::controls(1, 1e-3, 0.1));
        stepOnce(time);
        if (stopRequested()) std::_Exit(2);
        std::raise(SIGTERM);
        if (!stopRequested() || stopSignal() != SIGTERM) std::_Exit(3);
        if (!time.running()) std::_Exit(4);
        stepOnce(time);  // the step in progress finishes, is written, and is the last
        if (time.running() || !time.writeTime() || time.stopReason() != "signal 15") std::_Exit(5);
        std::raise(SIGINT);  // the default action now: terminate
        std::_Exit(6);
    };
    EXPECT_EXIT(run(), ::testing::KilledBySignal(SIGINT), "");
}

}  // namespace
}  // namespace spherule
