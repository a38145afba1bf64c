#include "io/FailureSnapshot.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "io/VtkIO.hpp"

namespace spherule {

std::filesystem::path failureSnapshotFile() { return std::filesystem::path("failure") / "particles.vtu"; }

std::vector<std::int64_t> offendingPoints(const PointTable& table, const std::vector<std::size_t>& suspects)
{
    const std::size_t n = table.size();
    std::vector<std::int64_t> offending(n, 0);
    bool nonFinite = false;
    auto mark = [&](std::size_t point) {
        offending[point] = 1;
        nonFinite = true;
    };
    for (std::size_t i = 0; i < table.points.size(); ++i)
        if (!std::isfinite(table.points[i])) mark(i / 3);
    for (const PointArray& array : table.arrays) {
        if (array.integer) continue;
        const auto components = static_cast<std::size_t>(array.components);
        for (std::size_t i = 0; i < array.real.size(); ++i)
            if (!std::isfinite(array.real[i])) mark(i / components);
    }
    if (!nonFinite)
        for (const std::size_t point : suspects)
            if (point < n) offending[point] = 1;
    return offending;
}

std::size_t writeFailureSnapshot(PointTable table, const std::filesystem::path& caseDir,
                                 const std::vector<std::size_t>& suspects)
{
    std::vector<std::int64_t> offending = offendingPoints(table, suspects);
    const auto count = static_cast<std::size_t>(std::count(offending.begin(), offending.end(), 1));
    table.arrays.push_back({"offending", 1, true, {}, std::move(offending)});
    writeVtu(table, caseDir / failureSnapshotFile(), true);
    return count;
}

}  // namespace spherule
