#include "io/Time.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <signal.h>
#include <sstream>
#include <system_error>

#include "core/Error.hpp"

namespace spherule {

namespace {

// A step that would reach its target within this fraction of the bound lands on it, so no
// step of a few ulps is ever left over (and a landing step may exceed the bound by this much).
constexpr double kLandingTolerance = 1e-6;

// The one global: a signal handler cannot reach an object.
volatile std::sig_atomic_t receivedStopSignal = 0;

extern "C" void onStopSignal(int signalNumber)
{
    receivedStopSignal = signalNumber;
    // A second signal terminates at once (sigaction is async-signal-safe).
    struct sigaction defaults {};
    defaults.sa_handler = SIG_DFL;
    sigemptyset(&defaults.sa_mask);
    sigaction(SIGINT, &defaults, nullptr);
    sigaction(SIGTERM, &defaults, nullptr);
}

// Shortest %g text that reads back as the same double (messages, the settings block).
std::string str(double value)
{
    char buffer[64];
    for (int precision = 1; precision < 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value) return buffer;
    }
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

const char* name(StartFrom v) { return v == StartFrom::startTime ? "startTime" : "latestTime"; }

const char* name(StopAt v)
{
    switch (v) {
    case StopAt::endTime: return "endTime";
    case StopAt::writeNow: return "writeNow";
    case StopAt::noWriteNow: return "noWriteNow";
    case StopAt::nextWrite: return "nextWrite";
    }
    return "";
}

const char* name(WriteControl v)
{
    switch (v) {
    case WriteControl::adjustableRunTime: return "adjustableRunTime";
    case WriteControl::runTime: return "runTime";
    case WriteControl::timeStep: return "timeStep";
    }
    return "";
}

const char* name(WriteFormat v) { return v == WriteFormat::binary ? "binary" : "ascii"; }

const char* name(TimeFormat v)
{
    switch (v) {
    case TimeFormat::general: return "general";
    case TimeFormat::fixed: return "fixed";
    case TimeFormat::scientific: return "scientific";
    }
    return "";
}

const char* yesNo(bool v) { return v ? "yes" : "no"; }

std::optional<double> parseTimeName(const std::string& text)
{
    double value = 0;
    const char* first = text.data();
    const char* last = first + text.size();
    const auto result = std::from_chars(first, last, value);
    if (result.ec != std::errc() || result.ptr != last || !std::isfinite(value)) return std::nullopt;
    return value;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Settings

std::vector<std::pair<std::string, std::string>> TimeControls::problems() const
{
    std::vector<std::pair<std::string, std::string>> found;
    if (!std::isfinite(startTime)) found.emplace_back("startTime", "must be a finite number");
    if (!std::isfinite(endTime))
        found.emplace_back("endTime", "must be a finite number");
    else if (std::isfinite(startTime) && endTime < startTime)
        found.emplace_back("endTime", "endTime " + str(endTime) + " is before startTime " + str(startTime));
    if (!(deltaT > 0) || !std::isfinite(deltaT))
        found.emplace_back("deltaT", "must be positive, got " + str(deltaT));
    if (!(maxDeltaT > 0)) found.emplace_back("maxDeltaT", "must be positive, got " + str(maxDeltaT));
    if (!(writeInterval > 0) || !std::isfinite(writeInterval))
        found.emplace_back("writeInterval", "must be positive, got " + str(writeInterval));
    else if (writeControl == WriteControl::timeStep && writeInterval != std::floor(writeInterval))
        found.emplace_back("writeInterval",
                           "must be a whole number of steps with writeControl timeStep, got " + str(writeInterval));
    if (purgeWrite < 0) found.emplace_back("purgeWrite", "must be 0 (keep all) or positive, got " + std::to_string(purgeWrite));
    if (timePrecision < 1 || timePrecision > 17)
        found.emplace_back("timePrecision", "must be between 1 and 17, got " + std::to_string(timePrecision));
    if (writePrecision < 1 || writePrecision > 17)
        found.emplace_back("writePrecision", "must be between 1 and 17, got " + std::to_string(writePrecision));
    if (logInterval < 1) found.emplace_back("logInterval", "must be at least 1, got " + std::to_string(logInterval));
    if (!(maxGrowth >= 1) || !std::isfinite(maxGrowth))
        found.emplace_back("maxGrowth", "must be at least 1, got " + str(maxGrowth));
    return found;
}

std::string describe(const TimeControls& c)
{
    std::ostringstream out;
    if (!c.application.empty()) out << "application     " << c.application << ";\n";
    out << "startFrom       " << name(c.startFrom) << ";\n"
        << "startTime       " << str(c.startTime) << ";\n"
        << "stopAt          " << name(c.stopAt) << ";\n"
        << "endTime         " << str(c.endTime) << ";\n"
        << "deltaT          " << str(c.deltaT) << ";\n"
        << "adjustTimeStep  " << yesNo(c.adjustTimeStep) << ";\n"
        << "maxDeltaT       " << str(c.maxDeltaT) << ";\n"
        << "writeControl    " << name(c.writeControl) << ";\n"
        << "writeInterval   " << str(c.writeInterval) << ";\n"
        << "purgeWrite      " << c.purgeWrite << ";\n"
        << "timeFormat      " << name(c.timeFormat) << ";\n"
        << "timePrecision   " << c.timePrecision << ";\n"
        << "writeFormat     " << name(c.writeFormat) << ";\n"
        << "writePrecision  " << c.writePrecision << ";\n"
        << "writeCompression " << yesNo(c.writeCompression) << ";\n"
        << "runTimeModifiable " << yesNo(c.runTimeModifiable) << ";\n"
        << "logInterval     " << c.logInterval << ";\n";
    return out.str();
}

const std::vector<std::string>& controlDictKeywords()
{
    static const std::vector<std::string> keywords{
        "application",   "startFrom",      "startTime",     "stopAt",           "endTime",
        "deltaT",        "adjustTimeStep", "maxDeltaT",     "writeControl",     "writeInterval",
        "purgeWrite",    "writeFormat",    "writePrecision", "writeCompression", "timeFormat",
        "timePrecision", "runTimeModifiable", "logInterval", "functions"};
    return keywords;
}

std::string formatTimeName(double time, int precision, TimeFormat format)
{
    if (time == 0) return "0";  // also -0
    const char* pattern = format == TimeFormat::general ? "%.*g" : format == TimeFormat::fixed ? "%.*f" : "%.*e";
    const int length = std::snprintf(nullptr, 0, pattern, precision, time);
    std::string text(static_cast<std::size_t>(length) + 1, '\0');
    std::snprintf(text.data(), text.size(), pattern, precision, time);
    text.resize(static_cast<std::size_t>(length));
    return text;
}

// ---------------------------------------------------------------------------------------
// FileWatcher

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

// ---------------------------------------------------------------------------------------
// Time

Time::Time(const TimeControls& controls) : controls_(controls)
{
    const auto problems = controls_.problems();
    if (!problems.empty()) throw Error(SourceLocation{}, problems.front().first, problems.front().second);
    origin_ = controls_.startTime;
    time_ = controls_.startTime;
    deltaT_ = controls_.deltaT;
    deltaT0_ = controls_.deltaT;
    lastWritten_ = time_;  // the start directory exists
    runTimeWriteIndex_ = runTimeWriteIndex(time_, 0);
}

void Time::restore(double time, long long timeIndex, double deltaT, double deltaT0)
{
    if (!std::isfinite(time) || timeIndex < 0)
        throw Error("restart state: invalid time " + str(time) + " or time index " + std::to_string(timeIndex));
    time_ = time;
    index_ = timeIndex;
    firstStep_ = timeIndex == 0 || !(deltaT > 0);
    deltaT_ = firstStep_ ? controls_.deltaT : deltaT;
    deltaT0_ = deltaT0 > 0 ? deltaT0 : deltaT_;
    stepChosen_ = false;
    writeTime_ = false;
    stopped_ = false;
    stopReason_.clear();
    lastWritten_ = time_;
    runTimeWriteIndex_ = runTimeWriteIndex(time_, firstStep_ ? 0 : deltaT_);
}

double Time::writeTimeValue(double k) const
{
    const double w = origin_ + k * controls_.writeInterval;
    // A grid through a negative startTime meets zero as a rounding residue (-0.3 + 3*0.1);
    // the write time meant is zero.
    return std::abs(w) < 1e-12 * controls_.writeInterval ? 0.0 : w;
}

double Time::nextWriteTarget(double margin) const
{
    // The first grid point beyond time_ + margin; the estimate from the division is off by
    // at most one either way.
    double k = std::floor((time_ - origin_) / controls_.writeInterval);
    for (int i = 0; i < 8 && writeTimeValue(k) <= time_ + margin; ++i) k += 1;
    for (int i = 0; i < 8 && writeTimeValue(k - 1) > time_ + margin; ++i) k -= 1;
    const double target = writeTimeValue(k);
    if (!(target > time_ + margin) || !(writeTimeValue(k - 1) <= time_ + margin))
        throw Error(SourceLocation{}, "writeInterval",
                    str(controls_.writeInterval) + " is below the resolution of the time " + str(time_));
    return target;
}

long long Time::runTimeWriteIndex(double time, double step) const
{
    // OpenFOAM's runTime rule: the step nearest each write time writes.
    return static_cast<long long>(std::floor((time - origin_ + 0.5 * step) / controls_.writeInterval));
}

double Time::chooseDeltaT(double stabilityLimit, const std::string& limitName)
{
    if (!running()) throw Error("Time::chooseDeltaT: the run has ended (" + stopReason_ + ")");
    if (!(stabilityLimit > 0))
        throw Error(SourceLocation{}, limitName, "time-step limit is not positive: " + str(stabilityLimit));

    landing_.reset();
    landingIsWrite_ = false;
    exceedsLimit_ = false;
    const double endTime = controls_.endTime;

    if (!controls_.adjustTimeStep) {
        double dt = controls_.deltaT;
        bound_ = dt;
        boundName_ = "deltaT";
        limitName_ = "deltaT";
        // Summing a fixed step drifts by about an ulp of the time per step: the landing
        // tolerance covers that too, so the run never ends on a step of a few ulps.
        const double drift = 1e-15 * std::max(std::abs(time_), std::abs(endTime)) * static_cast<double>(index_ + 1);
        const double remaining = endTime - time_;
        if (remaining <= dt + kLandingTolerance * dt + drift) {
            if (remaining != dt) limitName_ = "endTime";
            dt = remaining;
            landing_ = endTime;
        }
        exceedsLimit_ = dt > stabilityLimit;
        chosenDeltaT_ = dt;
        stepChosen_ = true;
        return dt;
    }

    // SPEC.md section 9: dt = min(physics limits, maxDeltaT, growth x last step, next write time).
    double cap = stabilityLimit;
    std::string capName = limitName;
    if (controls_.maxDeltaT < cap) {
        cap = controls_.maxDeltaT;
        capName = "maxDeltaT";
    }
    const double growthCap = firstStep_ ? controls_.deltaT : controls_.maxGrowth * deltaT_;
    if (growthCap < cap) {
        cap = growthCap;
        capName = firstStep_ ? "deltaT" : "growth";
    }
    bound_ = cap;
    boundName_ = capName;

    const double margin = kLandingTolerance * cap;
    double target = endTime;
    bool targetIsEnd = true;
    if (controls_.writeControl == WriteControl::adjustableRunTime) {
        const double nextWrite = nextWriteTarget(margin);
        if (nextWrite < endTime - margin) {
            target = nextWrite;
            targetIsEnd = false;
        }
    }

    // The remaining time in equal steps no longer than the bound (OpenFOAM's adjustDeltaT):
    // the target is hit exactly and the step before it is never a sliver.
    const double remaining = target - time_;
    const double steps = std::max(1.0, std::ceil(remaining / cap - kLandingTolerance));
    double dt = cap;
    if (steps == 1) {
        dt = remaining;
        landing_ = target;
        // A write time within the margin of endTime is merged into it (written as final).
        landingIsWrite_ = !targetIsEnd;
    } else {
        dt = remaining / steps;
    }
    // Over a long interval every step is shortened by a hair; only a fit that costs more
    // than 1% of the bound is reported as what limited the step.
    limitName_ = dt >= 0.99 * cap ? capName : targetIsEnd ? "endTime" : "writeTime";

    chosenDeltaT_ = dt;
    stepChosen_ = true;
    return dt;
}

void Time::advance()
{
    if (!stepChosen_) throw Error("Time::advance: no step chosen (call chooseDeltaT first)");
    deltaT0_ = deltaT_;
    deltaT_ = chosenDeltaT_;
    // Landing assigns the target: the stored time is then the write time startTime +
    // k writeInterval (or endTime) itself, not a sum of steps.
    time_ = landing_ ? *landing_ : time_ + deltaT_;
    ++index_;
    firstStep_ = false;
    stepChosen_ = false;

    writeTime_ = false;
    switch (controls_.writeControl) {
    case WriteControl::timeStep:
        writeTime_ = index_ % static_cast<long long>(controls_.writeInterval) == 0;
        break;
    case WriteControl::adjustableRunTime:
        if (controls_.adjustTimeStep) {
            writeTime_ = landing_ && landingIsWrite_;
            break;
        }
        [[fallthrough]];
    case WriteControl::runTime: {
        const long long index = runTimeWriteIndex(time_, deltaT_);
        writeTime_ = index > runTimeWriteIndex_;
        runTimeWriteIndex_ = index;
        break;
    }
    }
    landing_.reset();

    if (time_ >= controls_.endTime) {
        writeTime_ = true;  // the final state is always written
        stopReason_ = "endTime";
    }
    applyStopRequests();
}

void Time::stop(const std::string& reason, bool write)
{
    stopped_ = true;
    stopReason_ = reason;
    if (write) writeTime_ = true;
}

void Time::applyStopRequests()
{
    if (stopped_ || index_ == 0) return;
    if (stopRequested()) {
        stop("signal " + std::to_string(stopSignal()), true);
        return;
    }
    switch (controls_.stopAt) {
    case StopAt::endTime: break;
    case StopAt::writeNow: stop("stopAt writeNow", true); break;
    case StopAt::noWriteNow: stop("stopAt noWriteNow", false); break;
    case StopAt::nextWrite:
        if (writeTime_) stop("stopAt nextWrite", true);
        break;
    }
}

bool Time::running() const { return !stopped_ && time_ < controls_.endTime; }

bool Time::logTime() const
{
    return index_ % controls_.logInterval == 0 || writeTime_ || !running();
}

int Time::timeNamePrecision() const
{
    int precision = controls_.timePrecision;
    if (!lastWritten_ || *lastWritten_ == time_) return precision;
    // At most 17 significant digits tell two doubles apart; fixed notation counts decimals
    // and may need more for tiny times.
    const int most = controls_.timeFormat == TimeFormat::fixed ? 400 : 17;
    while (precision < most &&
           formatTimeName(time_, precision, controls_.timeFormat) ==
               formatTimeName(*lastWritten_, precision, controls_.timeFormat))
        ++precision;
    return precision;
}

std::string Time::timeName() const
{
    return formatTimeName(time_, timeNamePrecision(), controls_.timeFormat);
}

void Time::recordWrite() { lastWritten_ = time_; }

std::vector<std::filesystem::path>
Time::timeDirsToPurge(const std::vector<std::filesystem::path>& written) const
{
    const auto keep = static_cast<std::size_t>(controls_.purgeWrite);
    if (keep == 0 || written.size() <= keep) return {};
    return {written.begin(), written.end() - static_cast<std::ptrdiff_t>(keep)};
}

std::vector<TimeDirectory> Time::timeDirectories(const std::filesystem::path& caseDir)
{
    std::vector<TimeDirectory> found;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory(ec)) continue;
        const auto value = parseTimeName(entry.path().filename().string());
        if (!value) continue;
        if (!std::filesystem::is_regular_file(entry.path() / "particles.vtu", ec)) continue;
        found.push_back({*value, entry.path()});
    }
    std::sort(found.begin(), found.end(),
              [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return found;
}

std::optional<double> Time::latestTime(const std::filesystem::path& caseDir)
{
    const auto dirs = timeDirectories(caseDir);
    if (dirs.empty()) return std::nullopt;
    return dirs.back().value;
}

std::optional<TimeDirectory> Time::startDirectory(const std::filesystem::path& caseDir) const
{
    const auto dirs = timeDirectories(caseDir);
    if (dirs.empty()) return std::nullopt;
    if (controls_.startFrom == StartFrom::latestTime) return dirs.back();
    const std::string wanted = formatTimeName(controls_.startTime, controls_.timePrecision, controls_.timeFormat);
    for (const auto& dir : dirs)
        if (dir.value == controls_.startTime ||
            formatTimeName(dir.value, controls_.timePrecision, controls_.timeFormat) == wanted)
            return dir;
    return std::nullopt;
}

std::vector<std::string> Time::applyModified(const TimeControls& updated)
{
    const auto problems = updated.problems();
    if (!problems.empty()) throw Error(SourceLocation{}, problems.front().first, problems.front().second);

    std::vector<std::string> messages;
    const auto changed = [&](const char* key, const std::string& from, const std::string& to) {
        messages.push_back(std::string(key) + " " + from + " -> " + to);
    };
    const auto ignored = [&](const char* key) {
        messages.push_back(std::string(key) + " changed: ignored until the next start");
    };
    TimeControls& c = controls_;

    if (updated.endTime != c.endTime) {
        changed("endTime", str(c.endTime), str(updated.endTime));
        c.endTime = updated.endTime;
    }
    if (updated.stopAt != c.stopAt) {
        changed("stopAt", name(c.stopAt), name(updated.stopAt));
        c.stopAt = updated.stopAt;
    }
    if (updated.writeInterval != c.writeInterval) {
        changed("writeInterval", str(c.writeInterval), str(updated.writeInterval));
        c.writeInterval = updated.writeInterval;
        runTimeWriteIndex_ = runTimeWriteIndex(time_, index_ == 0 ? 0 : deltaT_);
    }
    if (updated.maxDeltaT != c.maxDeltaT) {
        changed("maxDeltaT", str(c.maxDeltaT), str(updated.maxDeltaT));
        c.maxDeltaT = updated.maxDeltaT;
    }
    if (updated.purgeWrite != c.purgeWrite) {
        changed("purgeWrite", std::to_string(c.purgeWrite), std::to_string(updated.purgeWrite));
        c.purgeWrite = updated.purgeWrite;
    }
    if (updated.logInterval != c.logInterval) {
        changed("logInterval", std::to_string(c.logInterval), std::to_string(updated.logInterval));
        c.logInterval = updated.logInterval;
    }
    if (updated.writeFormat != c.writeFormat) {
        changed("writeFormat", name(c.writeFormat), name(updated.writeFormat));
        c.writeFormat = updated.writeFormat;
    }
    if (updated.writePrecision != c.writePrecision) {
        changed("writePrecision", std::to_string(c.writePrecision), std::to_string(updated.writePrecision));
        c.writePrecision = updated.writePrecision;
    }
    if (updated.runTimeModifiable != c.runTimeModifiable) {
        changed("runTimeModifiable", yesNo(c.runTimeModifiable), yesNo(updated.runTimeModifiable));
        c.runTimeModifiable = updated.runTimeModifiable;
    }
    if (updated.deltaT != c.deltaT) {
        if (!c.adjustTimeStep) {
            changed("deltaT", str(c.deltaT), str(updated.deltaT));
            c.deltaT = updated.deltaT;
        } else {
            // With adjustTimeStep yes deltaT only caps the first step.
            ignored("deltaT");
        }
    }
    if (updated.startFrom != c.startFrom) ignored("startFrom");
    if (updated.startTime != c.startTime) ignored("startTime");
    if (updated.adjustTimeStep != c.adjustTimeStep) ignored("adjustTimeStep");
    if (updated.writeControl != c.writeControl) ignored("writeControl");
    if (updated.timeFormat != c.timeFormat) ignored("timeFormat");
    if (updated.timePrecision != c.timePrecision) ignored("timePrecision");
    if (updated.writeCompression != c.writeCompression) ignored("writeCompression");

    stepChosen_ = false;  // a chosen step may no longer fit the new settings
    // An endTime at (or a sliver beyond) the current time ends the run here, written.
    if (!stopped_ && c.endTime <= time_ + kLandingTolerance * deltaT_) {
        c.endTime = std::min(c.endTime, time_);
        stop("endTime", true);
    }
    applyStopRequests();
    return messages;
}

void Time::setFileCheckInterval(std::chrono::steady_clock::duration interval)
{
    fileCheckInterval_ = interval;
    if (watcher_) watcher_->setMinInterval(interval);
}

std::vector<std::string> Time::readIfModified(const std::filesystem::path& controlDict,
                                              const std::function<TimeControls()>& reread)
{
    if (!controls_.runTimeModifiable) return {};
    if (!watcher_ || watcher_->file() != controlDict) {
        // The first call takes the file as read at the start.
        watcher_.emplace(controlDict, fileCheckInterval_);
        return {};
    }
    if (!watcher_->changed()) return {};
    try {
        return applyModified(reread());
    } catch (const Error& error) {
        return {controlDict.string() + " not re-read, settings kept: " + error.what()};
    }
}

// ---------------------------------------------------------------------------------------
// Signals

void installStopSignalHandlers()
{
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // not SA_RESTART: a blocking read returns and the step finishes
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return receivedStopSignal != 0; }

int stopSignal() { return static_cast<int>(receivedStopSignal); }

}  // namespace spherule
