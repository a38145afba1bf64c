#pragma once
// A file's modification time and size, watched for run-time modification (runTimeModifiable
// yes: Time::readIfModified re-reads system/controlDict when it changes).
#include <chrono>
#include <cstdint>
#include <filesystem>

namespace spherule {

// Watches one file's modification time and size; stats it at most once per `minInterval`.
class FileWatcher {
public:
    explicit FileWatcher(std::filesystem::path file,
                         std::chrono::steady_clock::duration minInterval = std::chrono::seconds(1));
    // True once after each change seen since the previous call (or since construction).
    bool changed();
    const std::filesystem::path& file() const { return file_; }
    void setMinInterval(std::chrono::steady_clock::duration interval) { minInterval_ = interval; }

private:
    struct Stamp {
        std::filesystem::file_time_type modified{};
        std::uintmax_t size = 0;
        bool exists = false;
        bool operator==(const Stamp&) const = default;
    };
    Stamp stat() const;

    std::filesystem::path file_;
    std::chrono::steady_clock::duration minInterval_;
    std::chrono::steady_clock::time_point lastCheck_;
    Stamp stamp_;
};

}  // namespace spherule
