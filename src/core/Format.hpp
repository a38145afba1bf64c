#pragma once
// Numbers as the log and the error messages print them.
#include <cstdio>
#include <cstdlib>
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

// The shortest %g text that reads back as the same double (settings echoed in messages and
// in the log's settings block, so that they read back exactly).
inline std::string formatShortest(double value)
{
    char buffer[64];
    for (int precision = 1; precision < 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value) return buffer;
    }
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

// Text echoed into a message (a token, a keyword, an entry path) cut to `length` characters
// with an ellipsis: a runaway token (a megabyte of it) must not become the message.
inline std::string abbreviate(const std::string& text, std::size_t length = 60)
{
    if (text.size() <= length) return text;
    return text.substr(0, length) + "... (" + std::to_string(text.size()) + " characters)";
}

}  // namespace spherule
