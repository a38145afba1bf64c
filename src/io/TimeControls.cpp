// readTimeControls: system/controlDict -> TimeControls (CASES.md "system/controlDict").
// Kept apart from Time.cpp so that the clock links without the dictionary reader.
#include <algorithm>
#include <climits>

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "io/Time.hpp"

namespace spherule {

namespace {
int toInt(long long value) { return static_cast<int>(std::clamp<long long>(value, INT_MIN, INT_MAX)); }
}  // namespace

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
