#pragma once
// Plain logging to an output stream (std::cout by default): the solver log of CASES.md.
#include <chrono>
#include <iosfwd>
#include <string>

namespace spherule {

class Log {
public:
    explicit Log(std::ostream& out);
    void info(const std::string& line);     // one line, newline appended
    void warning(const std::string& line);  // "Warning: ..." to the log and stderr
    std::ostream& stream() { return out_; }

private:
    std::ostream& out_;
};

// Wall-clock stopwatch for the timing summary.
class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double seconds() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    void restart() { start_ = std::chrono::steady_clock::now(); }

private:
    std::chrono::steady_clock::time_point start_;
};

}  // namespace spherule
