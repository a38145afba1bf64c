#include "io/FileWatcher.hpp"

#include <system_error>

namespace spherule {

FileWatcher::FileWatcher(std::filesystem::path file, std::chrono::steady_clock::duration minInterval)
    : file_(std::move(file)), minInterval_(minInterval), lastCheck_(std::chrono::steady_clock::now()), stamp_(stat())
{
}

FileWatcher::Stamp FileWatcher::stat() const
{
    Stamp s;
    std::error_code ec;
    s.modified = std::filesystem::last_write_time(file_, ec);
    if (ec) return Stamp{};
    s.size = std::filesystem::file_size(file_, ec);
    if (ec) return Stamp{};
    s.exists = true;
    return s;
}

bool FileWatcher::changed()
{
    const auto now = std::chrono::steady_clock::now();
    if (now - lastCheck_ < minInterval_) return false;
    lastCheck_ = now;
    const Stamp current = stat();
    // A file being rewritten may vanish for a moment: wait for it to reappear.
    if (!current.exists || current == stamp_) return false;
    stamp_ = current;
    return true;
}

}  // namespace spherule
