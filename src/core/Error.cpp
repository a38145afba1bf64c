#include "core/Error.hpp"

#include <utility>

#include "core/Format.hpp"

namespace spherule {

std::string SourceLocation::str() const
{
    if (file.empty()) return {};
    std::string s = file;
    if (line > 0) {
        // Appended piecewise: GCC 12's -Wrestrict misfires on ":" + std::to_string(...) here.
        s += ':';
        s += std::to_string(line);
        if (column > 0) {
            s += ':';
            s += std::to_string(column);
        }
    }
    return s;
}

namespace {
std::string compose(const SourceLocation& where, const std::string& entry, const std::string& message)
{
    std::string s;
    const std::string w = where.str();
    if (!w.empty()) s += w + ": ";
    if (!entry.empty()) s += abbreviate(entry, 120) + ": ";
    return s + message;
}
}  // namespace

Error::Error(SourceLocation where, std::string entry, std::string message)
    : std::runtime_error(compose(where, entry, message)),
      where_(std::move(where)),
      entry_(std::move(entry)),
      message_(std::move(message))
{
}

Error::Error(std::string message) : std::runtime_error(message), message_(std::move(message)) {}

NumericalFailure::NumericalFailure(std::string message, std::vector<std::size_t> suspects)
    : Error(std::move(message)), suspects_(std::move(suspects))
{
}

}  // namespace spherule
