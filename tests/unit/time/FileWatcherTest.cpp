// io/FileWatcher: a change of a file seen once, at most one stat per interval.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "TimeTestSupport.hpp"
#include "io/FileWatcher.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;
using testing::touch;

// Moves the file's modification time on, so that a change shows on any file system clock.
void ageForward(const fs::path& file) { fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(2)); }

TEST(FileWatcher, AChangeIsSeenOnce)
{
    TempDir dir("watcher");
    const fs::path file = dir.path() / "controlDict";
    touch(file);
    FileWatcher watcher(file, std::chrono::seconds(0));
    EXPECT_FALSE(watcher.changed());  // as it was at construction
    ageForward(file);
    EXPECT_TRUE(watcher.changed());
    EXPECT_FALSE(watcher.changed());
    touch(file, "longer text");  // the size changes too
    ageForward(file);
    EXPECT_TRUE(watcher.changed());
}

TEST(FileWatcher, AVanishedFileIsNoChange)
{
    TempDir dir("vanished");
    const fs::path file = dir.path() / "controlDict";
    touch(file);
    FileWatcher watcher(file, std::chrono::seconds(0));
    fs::remove(file);
    EXPECT_FALSE(watcher.changed());
    touch(file, "rewritten");
    ageForward(file);
    EXPECT_TRUE(watcher.changed());
}

TEST(FileWatcher, StatsAtMostOncePerInterval)
{
    TempDir dir("interval");
    const fs::path file = dir.path() / "controlDict";
    touch(file);
    FileWatcher watcher(file, std::chrono::hours(1));
    ageForward(file);
    EXPECT_FALSE(watcher.changed());
    watcher.setMinInterval(std::chrono::seconds(0));
    EXPECT_TRUE(watcher.changed());
}

}  // namespace
}  // namespace spherule
