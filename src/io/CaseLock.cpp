#include "io/CaseLock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/Error.hpp"

namespace spherule {

namespace fs = std::filesystem;

namespace {

struct Holder {
    long pid = 0;
    std::string host;
    std::string application;
};

std::string hostName()
{
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
    return name;
}

// "pid <n>\nhost <name>\napplication <name>\n"; an unreadable or partial file holds pid 0.
Holder readHolder(const fs::path& file)
{
    Holder holder;
    std::ifstream in(file);
    std::string key;
    while (in >> key) {
        if (key == "pid")
            in >> holder.pid;
        else if (key == "host")
            in >> holder.host;
        else if (key == "application")
            in >> holder.application;
        else
            in.ignore(1 << 20, '\n');
    }
    return holder;
}

// kill(pid, 0) tells whether the process exists (EPERM: it does, owned by someone else).
bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Creates the file only if it does not exist (O_EXCL: two starting processes cannot both win).
bool createExclusively(const fs::path& file, const std::string& content)
{
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0) {
        if (errno == EEXIST) return false;
        throw Error(SourceLocation{file.string(), 0, 0}, "",
                    std::string("cannot create the case lock: ") + std::strerror(errno));
    }
    const bool written = ::write(fd, content.data(), content.size()) == static_cast<ssize_t>(content.size());
    ::close(fd);
    if (!written) {
        std::error_code ignored;
        fs::remove(file, ignored);
        throw Error(SourceLocation{file.string(), 0, 0}, "", "cannot write the case lock");
    }
    return true;
}

}  // namespace

fs::path caseLockFile(const fs::path& caseDir) { return caseDir / ".spherule.lock"; }

CaseLock::CaseLock(const fs::path& caseDir, const std::string& application,
                   const std::function<void(const std::string&)>& note)
    : file_(caseLockFile(caseDir))
{
    const std::string host = hostName();
    std::ostringstream content;
    content << "pid " << ::getpid() << "\nhost " << host << "\napplication " << application << '\n';
    content_ = content.str();
    const std::string shown = file_.filename().string();  // errors name case files relative to the case
    // A few rounds: a stale lock removed here may be taken by another starting process first.
    for (int attempt = 0; attempt < 3; ++attempt) {
        if (createExclusively(file_, content_)) return;
        const Holder holder = readHolder(file_);
        const std::string who = (holder.application.empty() ? std::string("process") : holder.application) +
                                " (pid " + std::to_string(holder.pid) + " on " +
                                (holder.host.empty() ? std::string("an unknown host") : holder.host) + ")";
        if (holder.host == host && alive(holder.pid))
            throw Error(SourceLocation{shown, 0, 0}, "",
                        "the case is in use by " + who + "; wait for it to end or stop it (kill -TERM " +
                            std::to_string(holder.pid) + ")");
        if (!holder.host.empty() && holder.host != host)
            throw Error(SourceLocation{shown, 0, 0}, "",
                        "the case is locked by " + who +
                            ", whose life cannot be checked from here; remove the file if that run has ended");
        std::error_code ec;
        fs::remove(file_, ec);
        if (ec)
            throw Error(SourceLocation{shown, 0, 0}, "", "cannot remove the stale case lock: " + ec.message());
        note("Took over the stale case lock " + shown + " of " + who + ", which is no longer running");
    }
    throw Error(SourceLocation{shown, 0, 0}, "", "cannot take the case lock: another process keeps taking it");
}

CaseLock::~CaseLock()
{
    // Another process may have taken the lock over (the file removed by hand meanwhile):
    // only our own lock is removed.
    std::ifstream in(file_);
    std::stringstream held;
    held << in.rdbuf();
    in.close();
    if (held.str() != content_) return;
    std::error_code ignored;
    fs::remove(file_, ignored);
}

}  // namespace spherule
