#pragma once
// Particle output with VTK's own XML writer/reader (.vtu: vertex cells, appended base64,
// zlib-compressed, Float64), the .pvd collection ParaView opens as a time series, and
// write-then-rename for every file.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/PointTable.hpp"

namespace spherule {

// Writes `writer(tmpPath)` to a temporary file beside `path`, then renames it over `path`:
// a reader never sees a half-written file. Throws spherule::Error on failure.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tmp)>& writer);

// The temporary files writeAtomically leaves behind when its process is killed mid-write
// (.<name>.tmp.<pid>.<n>), in `dir` and two levels below it (time directories,
// postProcessing/<name>/): removes them and returns their paths relative to `dir`. Only
// for a directory no live process writes into (the case lock held).
std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& dir);

// How writeVtu stores the arrays. Binary output is zlib-compressed (level 1) blocks with
// UInt64 headers, appended after the XML; base64 text, not raw bytes, because meshio 5.3
// (Debian 12) misreads some raw appended files: it renumbers the arrays' offsets in place
// while converting them, and a renumbered offset can equal a later array's raw one
// (ARCHITECTURE.md "Output encoding", with the measured cost).
enum class VtuEncoding {
    ascii,           // writeFormat ascii
    appendedBase64,  // writeFormat binary, the restart files
    appendedRaw,     // what Spherule 0.1 wrote (readVtu still reads it: restarts); tests and bench/vtuEncoding
    inlineBase64,    // each array's base64 inside its DataArray element; bench/vtuEncoding
};

// Round trip readVtu(writeVtu(t)) is bit-exact. Points and real arrays Float64, integer
// arrays Int64, field data Float64; one VTK_VERTEX cell per point.
// ASCII (VTK 9.1): values are printed shortest-round-trip, so exact except that -0.0 comes
// back as +0.0; and a 3-component array whose norm overflows (|v| > ~1e154, inf) makes
// VTK's own reader reject the file. Restart files are binary.
// Throws spherule::Error naming `file` for an inconsistent table (array sizes, duplicate
// names) or when the file cannot be written.
void writeVtu(const PointTable& table, const std::filesystem::path& file, VtuEncoding encoding);
// `binary` false writes ASCII (writeFormat ascii), true the appended base64 encoding.
void writeVtu(const PointTable& table, const std::filesystem::path& file, bool binary = true);

// Every point array keeps its name and component count; Float64 and Float32 arrays become
// real (Float32 widened exactly), every integer type becomes Int64 (UInt64 beyond Int64
// max is an error); string point arrays are an error. Field data: each numeric array of
// exactly one value becomes a fieldData entry; other field arrays are skipped.
// A missing, truncated or corrupt file throws one spherule::Error naming it; VTK prints
// nothing (its messages are collected into the error). So does a point array (or the
// points) holding more or fewer values than NumberOfPoints x components (entry
// NumberOfPoints): VTK alone would read the first NumberOfPoints and drop the rest.
PointTable readVtu(const std::filesystem::path& file);

// The ParaView collection at the case root: <case>.pvd listing (time, relative file).
class PvdSeries {
public:
    explicit PvdSeries(std::filesystem::path file);
    // Reads an existing collection (restart), keeping entries with time <= upTo. Replaces
    // the current entries; a missing file loads as empty; a malformed one throws
    // spherule::Error naming it.
    void load(double upTo);
    void add(double time, const std::string& relativeFile);  // replaces an equal time
    void remove(double time);                                 // purgeWrite
    // Atomically; times printed shortest-round-trip, so load() gives back the same doubles.
    void write() const;
    const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

private:
    std::filesystem::path file_;
    std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace spherule
