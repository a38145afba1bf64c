#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "io/CaseLock.hpp"
#include "io/VtkIO.hpp"
#include "ScratchDir.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

std::string hostName()
{
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    return name;
}

void writeLock(const fs::path& caseDir, long pid, const std::string& host)
{
    std::ofstream(caseLockFile(caseDir)) << "pid " << pid << "\nhost " << host << "\napplication spherule\n";
}

// A pid that no process holds any more: a child that has exited and been reaped.
long deadPid()
{
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

TEST(CaseLock, HoldsThePidAndGoesWithTheObject)
{
    ScratchDir dir;
    {
        const CaseLock lock(dir.path(), "spherule", [](const std::string&) {});
        std::ifstream in(caseLockFile(dir.path()));
        std::stringstream content;
        content << in.rdbuf();
        EXPECT_NE(content.str().find("pid " + std::to_string(::getpid()) + "\n"), std::string::npos);
        EXPECT_NE(content.str().find("host " + hostName() + "\n"), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(caseLockFile(dir.path())));
}

TEST(CaseLock, RefusedWhileALiveProcessHoldsIt)
{
    ScratchDir dir;
    const CaseLock first(dir.path(), "spherule", [](const std::string&) {});
    try {
        const CaseLock second(dir.path(), "spheruleParticles", [](const std::string&) {});
        FAIL() << "a second lock was taken";
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, ".spherule.lock");
        EXPECT_NE(std::string(e.what()).find("in use by spherule (pid " + std::to_string(::getpid())),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::exists(caseLockFile(dir.path())));  // the refused one leaves the holder's lock
}

TEST(CaseLock, RefusedWhenHeldOnAnotherHost)
{
    ScratchDir dir;
    writeLock(dir.path(), deadPid(), hostName() + "-elsewhere");
    EXPECT_THROW(CaseLock(dir.path(), "spherule", [](const std::string&) {}), Error);
}

TEST(CaseLock, TakenOverFromADeadProcess)
{
    ScratchDir dir;
    const long pid = deadPid();
    writeLock(dir.path(), pid, hostName());
    std::vector<std::string> notes;
    {
        const CaseLock lock(dir.path(), "spherule", [&](const std::string& line) { notes.push_back(line); });
        ASSERT_EQ(notes.size(), 1u);
        EXPECT_NE(notes[0].find("pid " + std::to_string(pid)), std::string::npos) << notes[0];
    }
    EXPECT_FALSE(fs::exists(caseLockFile(dir.path())));
}

TEST(CaseLock, AReplacedLockIsNotRemoved)
{
    ScratchDir dir;
    {
        const CaseLock lock(dir.path(), "spherule", [](const std::string&) {});
        writeLock(dir.path(), 1, hostName());  // removed by hand and taken by another run
    }
    EXPECT_TRUE(fs::exists(caseLockFile(dir.path())));
}

TEST(StaleTemporaries, RemovedTwoLevelsDownOnly)
{
    ScratchDir dir;
    fs::create_directories(dir / "0.5");
    fs::create_directories(dir / "postProcessing/minMax/0");
    const std::vector<std::string> stale = {".case.pvd.tmp.123.456", "0.5/.particles.vtu.tmp.123.7",
                                            "postProcessing/minMax/.x.dat.tmp.9.9"};
    const std::vector<std::string> kept = {"0.5/particles.vtu", ".hidden", "0.5/.particles.vtu.tmp.12a.3",
                                           "postProcessing/minMax/0/.y.dat.tmp.1.2"};
    for (const auto& f : stale) std::ofstream(dir / f) << "x";
    for (const auto& f : kept) std::ofstream(dir / f) << "x";
    const std::vector<fs::path> removed = removeStaleTemporaries(dir.path());
    ASSERT_EQ(removed.size(), stale.size());
    for (const auto& f : stale) EXPECT_FALSE(fs::exists(dir / f)) << f;
    for (const auto& f : kept) EXPECT_TRUE(fs::exists(dir / f)) << f;
}

}  // namespace
}  // namespace spherule
