#pragma once
// The failure snapshot (CASES.md "Output"): when a step fails, the particle state it left goes
// to failure/particles.vtu with the extra point field `offending` (Int64, 1 for the particles
// the failure is blamed on). Not a time directory and not in the .pvd series, so a restart
// (startFrom latestTime) and ParaView's time series never take it for a result.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/PointTable.hpp"

namespace spherule {

// failure/particles.vtu, relative to the case directory.
std::filesystem::path failureSnapshotFile();

// 1 for every point with a non-finite coordinate or real array value (U, p, T, ...); when all
// are finite, 1 for the `suspects` the failing model named (indices past the table ignored).
std::vector<std::int64_t> offendingPoints(const PointTable& table, const std::vector<std::size_t>& suspects);

// Adds `offending` to the table and writes caseDir/failure/particles.vtu with VTK's writer,
// binary (ASCII cannot hold the non-finite values a blow-up leaves: VtkIO.hpp), to a
// temporary name renamed over an earlier snapshot. Returns the number of offending points.
// Throws spherule::Error naming the file when it cannot be written.
std::size_t writeFailureSnapshot(PointTable table, const std::filesystem::path& caseDir,
                                 const std::vector<std::size_t>& suspects);

}  // namespace spherule
