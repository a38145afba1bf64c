// system/controlDict -> TimeControls (CASES.md "system/controlDict"): the settings' checks,
// their controlDict text (the log's settings block) and the reader.
#include "io/TimeControls.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/Format.hpp"
#include "io/Dictionary.hpp"

namespace spherule {

namespace {
int toInt(long long value) { return static_cast<int>(std::clamp<long long>(value, INT_MIN, INT_MAX)); }

const char* yesNo(bool v) { return v ? "yes" : "no"; }
}  // namespace

const char* toString(StartFrom v) { return v == StartFrom::startTime ? "startTime" : "latestTime"; }

const char* toString(StopAt v)
{
    switch (v) {
    case StopAt::endTime: return "endTime";
    case StopAt::writeNow: return "writeNow";
    case StopAt::noWriteNow: return "noWriteNow";
    case StopAt::nextWrite: return "nextWrite";
    }
    return "";
}

const char* toString(WriteControl v)
{
    switch (v) {
    case WriteControl::adjustableRunTime: return "adjustableRunTime";
    case WriteControl::runTime: return "runTime";
    case WriteControl::timeStep: return "timeStep";
    }
    return "";
}

const char* toString(WriteFormat v) { return v == WriteFormat::binary ? "binary" : "ascii"; }

const char* toString(TimeFormat v)
{
    switch (v) {
    case TimeFormat::general: return "general";
    case TimeFormat::fixed: return "fixed";
    case TimeFormat::scientific: return "scientific";
    }
    return "";
}

std::vector<std::pair<std::string, std::string>> TimeControls::problems() const
{
    const auto str = formatShortest;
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
    else if (writeControl != WriteControl::timeStep && std::isfinite(endTime) && std::isfinite(startTime) &&
             (endTime - startTime) / writeInterval > maxOutputTimes)
        found.emplace_back("writeInterval", "writeInterval " + str(writeInterval) + " gives " +
                                                formatNumber((endTime - startTime) / writeInterval) + " output times from startTime " +
                                                str(startTime) + " to endTime " + str(endTime) + ", more than " +
                                                str(maxOutputTimes));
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

double collapseReferenceDeltaT(const TimeControls& c)
{
    return c.adjustTimeStep && c.maxDeltaT < TimeControls{}.maxDeltaT ? c.maxDeltaT : c.deltaT;
}

std::string describe(const TimeControls& c)
{
    const auto str = formatShortest;
    std::ostringstream out;
    if (!c.application.empty()) out << "application     " << c.application << ";\n";
    out << "startFrom       " << toString(c.startFrom) << ";\n"
        << "startTime       " << str(c.startTime) << ";\n"
        << "stopAt          " << toString(c.stopAt) << ";\n"
        << "endTime         " << str(c.endTime) << ";\n"
        << "deltaT          " << str(c.deltaT) << ";\n"
        << "adjustTimeStep  " << yesNo(c.adjustTimeStep) << ";\n"
        << "maxDeltaT       " << str(c.maxDeltaT) << ";\n"
        << "writeControl    " << toString(c.writeControl) << ";\n"
        << "writeInterval   " << str(c.writeInterval) << ";\n"
        << "purgeWrite      " << c.purgeWrite << ";\n"
        << "timeFormat      " << toString(c.timeFormat) << ";\n"
        << "timePrecision   " << c.timePrecision << ";\n"
        << "writeFormat     " << toString(c.writeFormat) << ";\n"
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

TimeControls readTimeControls(const Dictionary& dict)
{
    dict.checkKeywords(controlDictKeywords());

    TimeControls c;
    c.application = dict.getWordOr("application", "");
    c.startFrom = dict.getChoiceOr("startFrom", {"startTime", "latestTime"}, "startTime") == "latestTime"
                      ? StartFrom::latestTime
                      : StartFrom::startTime;
    c.startTime = dict.getScalarOr("startTime", c.startTime, dim::time);

    const std::string stopAt =
        dict.getChoiceOr("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    c.stopAt = stopAt == "writeNow"     ? StopAt::writeNow
               : stopAt == "noWriteNow" ? StopAt::noWriteNow
               : stopAt == "nextWrite"  ? StopAt::nextWrite
                                        : StopAt::endTime;
    c.endTime = dict.getScalar("endTime", dim::time);
    c.deltaT = dict.getScalar("deltaT", dim::time);
    c.adjustTimeStep = dict.getSwitchOr("adjustTimeStep", c.adjustTimeStep);
    c.maxDeltaT = dict.getScalarOr("maxDeltaT", c.maxDeltaT, dim::time);

    const std::string writeControl =
        dict.getChoiceOr("writeControl", {"adjustableRunTime", "runTime", "timeStep"}, "adjustableRunTime");
    c.writeControl = writeControl == "timeStep" ? WriteControl::timeStep
                     : writeControl == "runTime" ? WriteControl::runTime
                                                 : WriteControl::adjustableRunTime;
    // A time for the run-time controls, a step count for timeStep: no dimension check.
    c.writeInterval = dict.getScalar("writeInterval");
    c.purgeWrite = toInt(dict.getIntOr("purgeWrite", c.purgeWrite));

    const std::string timeFormat = dict.getChoiceOr("timeFormat", {"general", "fixed", "scientific"}, "general");
    c.timeFormat = timeFormat == "fixed"        ? TimeFormat::fixed
                   : timeFormat == "scientific" ? TimeFormat::scientific
                                                : TimeFormat::general;
    c.timePrecision = toInt(dict.getIntOr("timePrecision", c.timePrecision));
    c.writeFormat =
        dict.getChoiceOr("writeFormat", {"binary", "ascii"}, "binary") == "ascii" ? WriteFormat::ascii : WriteFormat::binary;
    c.writePrecision = toInt(dict.getIntOr("writePrecision", c.writePrecision));
    // OpenFOAM writes either a switch or compressed/uncompressed.
    if (dict.found("writeCompression")) {
        c.writeCompression = dict.isSwitch("writeCompression")
                                 ? dict.getSwitch("writeCompression")
                                 : dict.getChoice("writeCompression", {"compressed", "uncompressed"}) == "compressed";
    }
    c.runTimeModifiable = dict.getSwitchOr("runTimeModifiable", c.runTimeModifiable);
    c.logInterval = dict.getIntOr("logInterval", c.logInterval);

    const auto problems = c.problems();
    if (!problems.empty()) throw dict.error(problems.front().first, problems.front().second);
    return c;
}

}  // namespace spherule
