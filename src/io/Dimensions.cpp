#include "io/Dimensions.hpp"

#include <cmath>
#include <cstdio>

namespace spherule {

namespace {
std::string exponentText(double e)
{
    if (e == std::floor(e) && std::abs(e) < 1e15) return std::to_string(static_cast<long long>(e));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", e);
    return buffer;
}
}  // namespace

std::string Dimensions::str() const
{
    if (any) return "[any]";
    std::string s = "[";
    for (std::size_t i = 0; i < exponent.size(); ++i) {
        if (i > 0) s += ' ';
        s += exponentText(exponent[i]);
    }
    return s + "]";
}

}  // namespace spherule
