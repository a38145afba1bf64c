#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <vector>

#include "core/Error.hpp"
#include "io/FailureSnapshot.hpp"
#include "io/VtkIO.hpp"
#include "ScratchDir.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Five points, a scalar p, a vector U and an integer id, all finite.
PointTable finiteTable()
{
    PointTable t;
    for (int i = 0; i < 5; ++i) t.points.insert(t.points.end(), {0.1 * i, 0.2 * i, 0.0});
    t.arrays.push_back({"id", 1, true, {}, {0, 1, 2, 3, 4}});
    t.arrays.push_back({"p", 1, false, {1, 2, 3, 4, 5}, {}});
    t.arrays.push_back({"U", 3, false, std::vector<double>(15, 0.5), {}});
    return t;
}

TEST(FailureSnapshot, FinitePointsTakeTheSuspects)
{
    const PointTable t = finiteTable();
    EXPECT_EQ(offendingPoints(t, {}), (std::vector<std::int64_t>{0, 0, 0, 0, 0}));
    // Indices past the table are ignored, not an out-of-range write.
    EXPECT_EQ(offendingPoints(t, {1, 4, 7}), (std::vector<std::int64_t>{0, 1, 0, 0, 1}));
}

TEST(FailureSnapshot, NonFiniteValuesOverrideTheSuspects)
{
    PointTable t = finiteTable();
    t.points[3 * 2 + 1] = inf;         // y of point 2
    t.arrays[1].real[0] = nan;         // p of point 0
    t.arrays[2].real[3 * 3 + 2] = -inf;  // U_z of point 3: the component maps to its point
    EXPECT_EQ(offendingPoints(t, {4}), (std::vector<std::int64_t>{1, 0, 1, 1, 0}));
}

TEST(FailureSnapshot, WritesEveryArrayPlusOffendingAndReplacesAnEarlierSnapshot)
{
    ScratchDir dir;
    PointTable t = finiteTable();
    t.fieldData = {{"time", 0.25}};
    EXPECT_EQ(writeFailureSnapshot(t, dir.path(), {3}), 1u);
    t.arrays[1].real[4] = nan;
    EXPECT_EQ(writeFailureSnapshot(t, dir.path(), {3}), 1u);

    EXPECT_EQ(failureSnapshotFile(), fs::path("failure") / "particles.vtu");
    const PointTable back = readVtu(dir.path() / failureSnapshotFile());
    ASSERT_EQ(back.size(), 5u);
    ASSERT_NE(back.find("offending"), nullptr);
    EXPECT_TRUE(back.find("offending")->integer);
    EXPECT_EQ(back.find("offending")->ints, (std::vector<std::int64_t>{0, 0, 0, 0, 1}));
    ASSERT_NE(back.find("p"), nullptr);
    EXPECT_TRUE(std::isnan(back.find("p")->real[4]));
    EXPECT_NE(back.find("U"), nullptr);
    EXPECT_NE(back.find("id"), nullptr);
    ASSERT_NE(back.findFieldData("time"), nullptr);
    EXPECT_EQ(*back.findFieldData("time"), 0.25);
    // Write-then-rename: no temporary file is left beside it.
    int files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path() / "failure")) ++files;
    EXPECT_EQ(files, 1);
}

TEST(FailureSnapshot, AnUnwritableDirectoryIsAnErrorNamingTheFile)
{
    ScratchDir dir;
    const fs::path blocker = dir / "case";
    { std::ofstream(blocker) << "a file where the case directory should be"; }
    try {
        writeFailureSnapshot(finiteTable(), blocker, {});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("particles.vtu"), std::string::npos) << e.what();
    }
}

TEST(NumericalFailure, IsAnErrorCarryingItsSuspects)
{
    try {
        throw NumericalFailure("flow: blow-up", {2, 5});
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "flow: blow-up");
        const auto* failure = dynamic_cast<const NumericalFailure*>(&e);
        ASSERT_NE(failure, nullptr);
        EXPECT_EQ(failure->suspects(), (std::vector<std::size_t>{2, 5}));
    }
}

}  // namespace
}  // namespace spherule
