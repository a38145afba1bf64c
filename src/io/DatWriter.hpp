#pragma once
// The text table of a function object: postProcessing/<name>/<startTime>/<name>.dat, one
// `# Time col1 col2 ...` header line, then one row per write, space-aligned, flushed after
// every row so that a killed run keeps every row it wrote.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace spherule {

class DatWriter {
public:
    // Creates the directories and writes the header. If `file` already exists (a rerun into
    // the same startTime directory) it is kept untouched and the table goes to
    // `<stem>_<startTime><ext>` beside it, startTime being the parent directory's name (as
    // OpenFOAM does), or `<stem>_<startTime>_2<ext>`, `_3`, ... if that exists too.
    // Column names are single words (no white space). Throws spherule::Error naming the
    // file when a name is invalid or the file cannot be created.
    DatWriter(std::filesystem::path file, std::vector<std::string> columns);

    // One row: time (%.12g) and one value per column (%.10g). Throws spherule::Error if the
    // number of values differs from the number of columns or the write fails.
    void write(double time, std::span<const double> values);
    void write(double time, std::initializer_list<double> values)
    {
        write(time, std::span<const double>(values.begin(), values.size()));
    }

    const std::filesystem::path& file() const { return file_; }  // the file actually written
    const std::vector<std::string>& columns() const { return columns_; }

private:
    std::filesystem::path file_;
    std::vector<std::string> columns_;
    std::vector<int> widths_;  // per column, the time column first
    std::ofstream out_;
    std::string row_;          // reused for each row
};

}  // namespace spherule
