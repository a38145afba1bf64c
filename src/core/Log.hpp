#pragma once
// Plain logging to an output stream (std::cout by default): the solver log of CASES.md.
#include <chrono>
#include <cstdlib>
#include <ctime>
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

// Stopwatch for the timing summary: wall clock, or the process CPU time (all threads) when
// the environment has SPHERULE_CLOCK=cpu - the steady measure for benchmarks on a machine
// shared with other work (bench/flow), where wall time counts the other jobs' share.
class Stopwatch {
public:
    Stopwatch() : start_(now()) {}
    double seconds() const { return now() - start_; }
    void restart() { start_ = now(); }

    static bool measuresCpuTime()
    {
        static const bool cpu = [] {
            const char* clock = std::getenv("SPHERULE_CLOCK");
            return clock != nullptr && std::string(clock) == "cpu";
        }();
        return cpu;
    }

private:
    static double now()
    {
        if (measuresCpuTime()) {
            timespec t{};
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
            return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }

    double start_;
};

}  // namespace spherule
