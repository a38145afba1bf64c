// io/TimeDirectories: OpenFOAM time names and the scan of a case's time directories.
#include <gtest/gtest.h>

#include "TimeTestSupport.hpp"
#include "io/TimeDirectories.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;
using testing::touch;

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

TEST(TimeDirectories, LatestTimeScansNumericDirectoriesWithParticles)
{
    TempDir dir("latest");
    for (const char* name : {"0", "0.01", "0.025", "1e-05", "constant", "0.orig", "system"}) {
        fs::create_directories(dir.path() / name);
        touch(dir.path() / name / "particles.vtu");
    }
    fs::create_directories(dir.path() / "0.5");  // no particles.vtu: not a time directory
    fs::create_directories(dir.path() / "inf");
    touch(dir.path() / "inf" / "particles.vtu");
    touch(dir.path() / "0.3");  // a file

    ASSERT_TRUE(latestTime(dir.path()).has_value());
    EXPECT_EQ(*latestTime(dir.path()), 0.025);
    const auto dirs = timeDirectories(dir.path());
    ASSERT_EQ(dirs.size(), 4u);
    EXPECT_EQ(dirs[0].value, 0);
    EXPECT_EQ(dirs[1].value, 1e-05);
    EXPECT_EQ(dirs[1].path.filename(), "1e-05");
    EXPECT_EQ(dirs[3].value, 0.025);

    TimeControls c = testing::controls(1, 1e-3, 0.01);
    EXPECT_EQ(startDirectory(c, dir.path())->path.filename(), "0");
    c.startFrom = StartFrom::latestTime;
    EXPECT_EQ(startDirectory(c, dir.path())->path.filename(), "0.025");

    TempDir empty("empty");
    EXPECT_FALSE(latestTime(empty.path()).has_value());
    EXPECT_FALSE(latestTime(empty.path() / "missing").has_value());
}

}  // namespace
}  // namespace spherule
