#pragma once
// The run's clock, as OpenFOAM's runTime: the system/controlDict settings (CASES.md
// "system/controlDict"), the choice of each step (SPEC.md section 9), write times that are
// hit exactly, OpenFOAM time names, run-time modification, stop signals and restart.
//
// The solver loop this class is written for:
//
//     Time time(readTimeControls(controlDict));
//     if (auto dir = time.startDirectory(caseDir)) { read it; time.restore(t, i, dt, dt0); }
//     installStopSignalHandlers();
//     while (time.running()) {
//         const double dt = time.chooseDeltaT(stabilityLimit, nameOfThatLimit);
//         ... advance the particles by dt ...
//         time.advance();
//         time.readIfModified(controlDictPath, reread);  // may make this step the last, written one
//         if (time.writeTime()) { write time.timeName(); time.recordWrite(); purge; }
//     }
//
// Stop requests (stopAt writeNow, SIGINT/SIGTERM, endTime lowered below the current time)
// act on the step just taken by advance(): that state is written and running() turns false.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace spherule {

class Dictionary;

enum class StartFrom { startTime, latestTime };
// OpenFOAM's four: writeNow writes the next state and stops; noWriteNow stops without
// writing it; nextWrite runs on to the next write time and stops there.
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
// adjustableRunTime: write every writeInterval of simulated time, steps shortened to hit
// each write time exactly (with adjustTimeStep yes; with adjustTimeStep no it acts as
// runTime). runTime: write at the step nearest each write time, steps not shortened.
// timeStep: write every writeInterval steps.
enum class WriteControl { adjustableRunTime, runTime, timeStep };
enum class WriteFormat { binary, ascii };
// OpenFOAM's timeFormat: general (%g, the default), fixed (%f), scientific (%e).
enum class TimeFormat { general, fixed, scientific };

// Every controlDict setting, with its default. endTime, deltaT and writeInterval are
// required in a controlDict (readTimeControls); their zero defaults here fail validation.
struct TimeControls {
    std::string application;  // informative, as in OpenFOAM
    StartFrom startFrom = StartFrom::startTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;  // the first step (a cap on it with adjustTimeStep yes), or the fixed step
    bool adjustTimeStep = true;
    double maxDeltaT = 1e300;  // no cap
    WriteControl writeControl = WriteControl::adjustableRunTime;
    double writeInterval = 0;  // simulated time, or a whole number of steps for timeStep
    int purgeWrite = 0;        // > 0: keep only the newest purgeWrite time directories
    TimeFormat timeFormat = TimeFormat::general;
    int timePrecision = 6;
    WriteFormat writeFormat = WriteFormat::binary;
    int writePrecision = 6;      // digits of ascii output
    bool writeCompression = true;  // accepted for OpenFOAM files; .vtu output is always compressed
    bool runTimeModifiable = true;
    long long logInterval = 1;  // steps between progress lines
    // Not a controlDict entry: sphSchemes timeStep.maxGrowth (SPEC.md section 9).
    double maxGrowth = 1.2;

    // Each invalid setting as (entry, message), in entry order; empty when valid.
    std::vector<std::pair<std::string, std::string>> problems() const;
};

// The resolved settings in controlDict syntax, one entry per line (the log's settings block).
std::string describe(const TimeControls& controls);

// Every keyword a controlDict may hold (OpenFOAM's own included, `functions` for the
// function objects), for Dictionary::checkKeywords.
const std::vector<std::string>& controlDictKeywords();

// Reads system/controlDict: unknown keywords first (with a suggestion), then each entry,
// then the cross-entry checks, every error located at its entry.
TimeControls readTimeControls(const Dictionary& controlDict);

// OpenFOAM's time name: `format` with `precision` significant digits (general: shortest
// %g form, so 0.1 + 0.2 is "0.3" and 1e-5 is "1e-05"); zero is always "0".
std::string formatTimeName(double time, int precision, TimeFormat format = TimeFormat::general);

// A numbered output directory of a case.
struct TimeDirectory {
    double value = 0;
    std::filesystem::path path;
};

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

class Time {
public:
    // Throws spherule::Error when a setting is invalid. The clock starts at startTime,
    // index 0; restart with restore().
    explicit Time(const TimeControls& controls);

    const TimeControls& controls() const { return controls_; }

    // --- state (the .vtu field data: time, timeIndex, deltaT, deltaT0) ---
    double value() const { return time_; }
    long long timeIndex() const { return index_; }
    double deltaT() const { return deltaT_; }    // the last step taken (before any: controlDict deltaT)
    double deltaT0() const { return deltaT0_; }  // the step before it
    // Continues from a written state. index 0 means a fresh start (the first step is then
    // capped by the controlDict deltaT, as without restore). Write times stay on the grid
    // startTime + k writeInterval of the controlDict's startTime, so a restarted run takes
    // bit-for-bit the steps of an uninterrupted one.
    void restore(double time, long long timeIndex, double deltaT, double deltaT0);

    // --- stepping (SPEC.md section 9) ---
    // The next step, given the smallest stability limit of the physics and its name (`cfl`,
    // `heat`, ...; +infinity when nothing limits). adjustTimeStep yes:
    // min(limit, maxDeltaT, maxGrowth * last step), the first step also capped by deltaT;
    // then fitted to the next target (the next write time with adjustableRunTime, endTime
    // always): the remaining time is split into equal steps no longer than that bound, so
    // a target is hit exactly and no sliver step is left (a landing step may exceed the
    // bound by 1 part in 10^6 instead). adjustTimeStep no: deltaT, the last step shortened to
    // land on endTime. Idempotent until advance().
    double chooseDeltaT(double stabilityLimit, const std::string& limitName);
    // What bound the chosen step (the log's column): the caller's limit name, "maxDeltaT",
    // "growth", "deltaT" (first step, or a fixed step), or "writeTime"/"endTime" when fitting
    // to that target shortened the step by more than 1% of the bound.
    const std::string& limitName() const { return limitName_; }
    // The bound before the step was fitted to a target, and its name.
    const std::string& boundName() const { return boundName_; }
    double bound() const { return bound_; }
    // adjustTimeStep no and the fixed step exceeds the stability limit: the caller warns.
    bool exceedsStabilityLimit() const { return exceedsLimit_; }

    // Takes the chosen step: deltaT0 = deltaT, deltaT = chosen, time += chosen (or exactly the
    // target it landed on), index + 1; decides writeTime() and applies stop requests.
    void advance();

    // This state is to be written: a write time of writeControl, the final time, or a stop
    // request (stopAt writeNow, signal).
    bool writeTime() const { return writeTime_; }
    // A progress line is due: every logInterval steps, at writes and at the end.
    bool logTime() const;
    // False once endTime is reached or a stop request took effect.
    bool running() const;
    // Why running() turned false ("endTime", "stopAt writeNow", "signal 2", ...); empty while running.
    const std::string& stopReason() const { return stopReason_; }

    // --- names and directories ---
    // The current time's name. If it equals the last written time's name at timePrecision
    // (distinct values), digits are added until the two differ: directories never collide.
    std::string timeName() const;
    int timeNamePrecision() const;  // the digits timeName() uses (> timePrecision: warn)
    // The caller wrote the current state: later names are kept distinct from this one.
    void recordWrite();
    // Of the directories this run wrote (oldest first), those purgeWrite no longer keeps.
    std::vector<std::filesystem::path>
    timeDirsToPurge(const std::vector<std::filesystem::path>& written) const;
    // The case's numbered directories holding particles.vtu, by increasing time.
    static std::vector<TimeDirectory> timeDirectories(const std::filesystem::path& caseDir);
    static std::optional<double> latestTime(const std::filesystem::path& caseDir);
    // The directory to start from: the newest (startFrom latestTime) or the one named for
    // startTime (startFrom startTime); none if the case has no such directory.
    std::optional<TimeDirectory> startDirectory(const std::filesystem::path& caseDir) const;

    // --- run-time modification (runTimeModifiable yes) ---
    // Applies a re-read controlDict. Applied: endTime, stopAt, writeInterval, maxDeltaT,
    // purgeWrite, logInterval, writeFormat, writePrecision, and deltaT when adjustTimeStep is
    // no. Other changes are reported as ignored until a restart. An endTime at or below the
    // current time ends the run at this (written) step. Returns one message per change.
    std::vector<std::string> applyModified(const TimeControls& updated);
    // With runTimeModifiable yes: if `controlDict` changed (stat at most once per
    // fileCheckInterval), calls `reread` and applies its settings. A reread that throws
    // spherule::Error keeps the current settings; its message is returned. Call it after
    // advance() and before the writeTime() check.
    std::vector<std::string> readIfModified(const std::filesystem::path& controlDict,
                                            const std::function<TimeControls()>& reread);
    void setFileCheckInterval(std::chrono::steady_clock::duration interval);

private:
    double writeTimeValue(double k) const;  // startTime + k writeInterval
    double nextWriteTarget(double margin) const;
    long long runTimeWriteIndex(double time, double step) const;
    void applyStopRequests();
    void stop(const std::string& reason, bool write);

    TimeControls controls_;
    double origin_ = 0;  // the controlDict's startTime: the write-time grid

    double time_ = 0;
    long long index_ = 0;
    double deltaT_ = 0;
    double deltaT0_ = 0;
    bool firstStep_ = true;

    bool stepChosen_ = false;
    double chosenDeltaT_ = 0;
    std::optional<double> landing_;  // the exact time the chosen step lands on
    bool landingIsWrite_ = false;
    std::string limitName_;
    std::string boundName_;
    double bound_ = 0;
    bool exceedsLimit_ = false;

    bool writeTime_ = false;
    long long runTimeWriteIndex_ = 0;
    bool stopped_ = false;
    std::string stopReason_;

    std::optional<double> lastWritten_;

    std::optional<FileWatcher> watcher_;
    std::chrono::steady_clock::duration fileCheckInterval_ = std::chrono::seconds(1);
};

// SIGINT/SIGTERM set a flag that stopRequested() reports (Time::advance() turns it into a
// written last step); each handler is reset to the default on the first signal, so a
// second one terminates at once.
void installStopSignalHandlers();
bool stopRequested();
int stopSignal();  // the signal received, 0 if none

}  // namespace spherule
