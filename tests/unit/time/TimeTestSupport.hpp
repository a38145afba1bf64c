#pragma once
// Settings shared by the time tests.
#include "io/Time.hpp"

namespace spherule::testing {

inline TimeControls controls(double endTime, double deltaT, double writeInterval)
{
    TimeControls c;
    c.endTime = endTime;
    c.deltaT = deltaT;
    c.writeInterval = writeInterval;
    return c;
}

}  // namespace spherule::testing
