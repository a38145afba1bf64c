#pragma once
// The system/controlDict settings (CASES.md "system/controlDict"): what they are, their
// defaults, their checks, and how they are read and printed. The clock that obeys them is
// time/Time.hpp.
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

// More output times than this between startTime and endTime (writeInterval far below the
// run's length) is an input error: the run would write for ever.
inline constexpr double maxOutputTimes = 1e7;

// The scale of the collapsed-time-step checks (physics/StepGuard.hpp, FlowGuard): maxDeltaT
// where it caps an adjustable step, else deltaT.
double collapseReferenceDeltaT(const TimeControls& controls);

// Each choice as the controlDict writes it.
const char* toString(StartFrom v);
const char* toString(StopAt v);
const char* toString(WriteControl v);
const char* toString(WriteFormat v);
const char* toString(TimeFormat v);

// The resolved settings in controlDict syntax, one entry per line (the log's settings block).
std::string describe(const TimeControls& controls);

// Every keyword a controlDict may hold (OpenFOAM's own included, `functions` for the
// function objects), for Dictionary::checkKeywords.
const std::vector<std::string>& controlDictKeywords();

// Reads system/controlDict: unknown keywords first (with a suggestion), then each entry,
// then the cross-entry checks, every error located at its entry.
TimeControls readTimeControls(const Dictionary& controlDict);

}  // namespace spherule
