// Time::timeName: names kept distinct from the last written one.
#include <gtest/gtest.h>

#include "TimeTestSupport.hpp"

namespace spherule {
namespace {

TEST(TimeName, CollidingNamesGetMoreDigits)
{
    TimeControls c = testing::controls(1.001, 1e-4, 1e-4);
    c.startTime = 1;
    c.timePrecision = 3;
    Time time(c);
    EXPECT_EQ(time.timeName(), "1");

    time.chooseDeltaT(1, "cfl");
    time.advance();
    ASSERT_TRUE(time.writeTime());
    EXPECT_EQ(time.value(), 1 + 1 * 1e-4);
    // "1" at three digits, as the start directory: five digits tell them apart.
    EXPECT_EQ(time.timeName(), "1.0001");
    EXPECT_EQ(time.timeNamePrecision(), 5);
    time.recordWrite();

    time.chooseDeltaT(1, "cfl");
    time.advance();
    EXPECT_EQ(time.timeName(), "1.0002");
    time.recordWrite();
}

TEST(TimeName, DistinctNamesKeepThePrecision)
{
    Time time(testing::controls(1, 0.01, 0.01));
    time.chooseDeltaT(1, "cfl");
    time.advance();
    EXPECT_EQ(time.timeName(), "0.01");
    EXPECT_EQ(time.timeNamePrecision(), 6);
}

}  // namespace
}  // namespace spherule
