#include "io/DatWriter.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <system_error>

#include "core/Error.hpp"
#include "io/WriteFailure.hpp"

namespace spherule {

namespace fs = std::filesystem;

namespace {

// Widest text of %.12g and %.10g ("-1.23456789012e-308", "-1.234567891e-308").
constexpr int timeWidth = 19;
constexpr int valueWidth = 17;

Error fileError(const fs::path& file, const std::string& message)
{
    return Error(SourceLocation{file.string(), 0, 0}, "", message);
}

// A failed stream operation with the system's reason (errno cleared before it): "cannot write
// row: no space left on device".
Error streamError(const fs::path& file, const std::string& what)
{
    return fileError(file, errno != 0 ? what + ": " + systemErrorText(errno) : what);
}

fs::path unusedName(const fs::path& file)
{
    std::error_code ec;
    if (!fs::exists(file, ec)) return file;
    const std::string startTime = file.parent_path().filename().string();
    std::string base = file.stem().string();
    if (!startTime.empty()) base.append("_").append(startTime);
    for (int copy = 1;; ++copy) {
        std::string name = base;
        if (copy > 1) name.append("_").append(std::to_string(copy));
        name += file.extension().string();
        fs::path candidate = file.parent_path() / name;
        if (!fs::exists(candidate, ec)) return candidate;
    }
}

void appendPadded(std::string& line, const char* text, int width)
{
    line += text;
    const int length = static_cast<int>(std::char_traits<char>::length(text));
    line.append(static_cast<std::size_t>(std::max(1, width - length + 1)), ' ');
}

}  // namespace

DatWriter::DatWriter(fs::path file, std::vector<std::string> columns) : columns_(std::move(columns))
{
    // One word per column keeps the table readable by numpy.loadtxt, gnuplot and awk.
    const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    for (const std::string& name : columns_)
        if (name.empty() || std::any_of(name.begin(), name.end(), blank))
            throw fileError(file, "column name '" + name + "' is empty or contains white space");
    if (const fs::path parent = file.parent_path(); !parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw fileError(file, "cannot create directory '" + parent.string() + "': " + ec.message());
    }
    file_ = unusedName(file);
    errno = 0;
    out_.open(file_, std::ios::out | std::ios::trunc);
    if (!out_) throw streamError(file_, "cannot create file");

    // The "# " of the header shifts its first name: the time column is padded to match.
    widths_.push_back(timeWidth);
    for (const std::string& name : columns_) widths_.push_back(std::max(valueWidth, static_cast<int>(name.size())));
    std::string header = "# ";
    appendPadded(header, "Time", widths_[0] - 2);
    for (std::size_t c = 0; c < columns_.size(); ++c) appendPadded(header, columns_[c].c_str(), widths_[c + 1]);
    header.erase(header.find_last_not_of(' ') + 1);
    errno = 0;
    out_ << header << '\n' << std::flush;
    if (!out_) throw streamError(file_, "cannot write header");
}

void DatWriter::write(double time, std::span<const double> values)
{
    if (values.size() != columns_.size())
        throw fileError(file_, "row of " + std::to_string(values.size()) + " values for " +
                                   std::to_string(columns_.size()) + " columns");
    char number[32];
    row_.clear();
    std::snprintf(number, sizeof number, "%.12g", time);
    appendPadded(row_, number, widths_[0]);
    for (std::size_t c = 0; c < values.size(); ++c) {
        std::snprintf(number, sizeof number, "%.10g", values[c]);
        appendPadded(row_, number, widths_[c + 1]);
    }
    row_.erase(row_.find_last_not_of(' ') + 1);
    row_ += '\n';
    errno = 0;
    out_ << row_ << std::flush;  // a killed run keeps every row written so far
    if (!out_) throw streamError(file_, "cannot write row");
}

}  // namespace spherule
