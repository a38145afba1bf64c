#pragma once
// One writer per case: the lock file <case>/.spherule.lock holds the pid and host of the
// application writing into the case. Taken at start, refused while its holder lives, taken
// over when the holder is gone (a killed run), released when the lock object goes: on a
// normal end, an error (the exception unwinds it) and a SIGINT/SIGTERM stop (the run ends
// normally after the step in progress).
#include <filesystem>
#include <functional>
#include <string>

namespace spherule {

class CaseLock {
public:
    // Throws spherule::Error naming the lock file when a live process holds it (or a process
    // on another host, whose life cannot be checked). `note` receives the one log line of a
    // take-over of a stale lock.
    CaseLock(const std::filesystem::path& caseDir, const std::string& application,
             const std::function<void(const std::string&)>& note);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    std::string content_;  // what this process wrote: released only while it is still ours
};

// The lock file of a case.
std::filesystem::path caseLockFile(const std::filesystem::path& caseDir);

}  // namespace spherule
