#pragma once
// Numbers as the log and the error messages print them.
#include <iomanip>
#include <sstream>
#include <string>

namespace spherule {

// v with `precision` significant digits (the stream default is 6).
inline std::string formatNumber(double v, int precision = 6)
{
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
}

}  // namespace spherule
