#pragma once
// Settings and scratch directories shared by the time tests.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "time/Time.hpp"

namespace spherule::testing {

inline TimeControls controls(double endTime, double deltaT, double writeInterval)
{
    TimeControls c;
    c.endTime = endTime;
    c.deltaT = deltaT;
    c.writeInterval = writeInterval;
    return c;
}

// A fresh directory under the system temporary directory, removed afterwards.
class TempDir {
public:
    explicit TempDir(const std::string& name)
        : path_(std::filesystem::temp_directory_path() / ("spherule_time_" + name + "_" + std::to_string(::getpid())))
    {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// One step under a fixed stability limit `cfl`.
inline void stepOnce(Time& time, double limit = 1e-3)
{
    time.chooseDeltaT(limit, "cfl");
    time.advance();
}

inline void touch(const std::filesystem::path& file, const std::string& text = "x")
{
    std::ofstream(file) << text;
}

}  // namespace spherule::testing
