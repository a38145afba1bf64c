#pragma once
// Particle output with VTK's own XML writer/reader (.vtu: vertex cells, appended binary,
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

// `binary` false writes ASCII (writeFormat ascii). Round trip readVtu(writeVtu(t)) is bit-exact.
void writeVtu(const PointTable& table, const std::filesystem::path& file, bool binary = true);
PointTable readVtu(const std::filesystem::path& file);

// The ParaView collection at the case root: <case>.pvd listing (time, relative file).
class PvdSeries {
public:
    explicit PvdSeries(std::filesystem::path file);
    // Reads an existing collection (restart), keeping entries with time <= upTo.
    void load(double upTo);
    void add(double time, const std::string& relativeFile);  // replaces an equal time
    void remove(double time);                                 // purgeWrite
    void write() const;                                       // atomically
    const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

private:
    std::filesystem::path file_;
    std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace spherule
