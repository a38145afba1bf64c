#include <gtest/gtest.h>

#include "TimeTestSupport.hpp"

namespace spherule {
namespace {

TEST(TimeName, GeneralFormatAsOpenFoamWritesIt)
{
    EXPECT_EQ(formatTimeName(0, 6), "0");
    EXPECT_EQ(formatTimeName(-0.0, 6), "0");
    EXPECT_EQ(formatTimeName(0.01, 6), "0.01");
    EXPECT_EQ(formatTimeName(0.025, 6), "0.025");
    EXPECT_EQ(formatTimeName(1e-5, 6), "1e-05");
    EXPECT_EQ(formatTimeName(100, 6), "100");
    EXPECT_EQ(formatTimeName(0.5, 6), "0.5");
    EXPECT_EQ(formatTimeName(1e6, 6), "1e+06");
    EXPECT_EQ(formatTimeName(123456789.0, 6), "1.23457e+08");
    EXPECT_EQ(formatTimeName(-0.25, 6), "-0.25");
}

TEST(TimeName, AccumulatedRoundingDoesNotShowInTheName)
{
    const double sum = 0.1 + 0.2;
    ASSERT_NE(sum, 0.3);
    EXPECT_EQ(formatTimeName(sum, 6), "0.3");
    double tenths = 0;
    for (int i = 0; i < 10; ++i) tenths += 0.1;
    ASSERT_NE(tenths, 1.0);
    EXPECT_EQ(formatTimeName(tenths, 6), "1");
    EXPECT_EQ(formatTimeName(0.1f, 6), "0.1");  // 0.10000000149 as a double
}

TEST(TimeName, PrecisionAndOtherFormats)
{
    EXPECT_EQ(formatTimeName(0.123456789, 3), "0.123");
    EXPECT_EQ(formatTimeName(0.123456789, 9), "0.123456789");
    EXPECT_EQ(formatTimeName(0.01, 6, TimeFormat::fixed), "0.010000");
    EXPECT_EQ(formatTimeName(0.01, 3, TimeFormat::scientific), "1.000e-02");
}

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
