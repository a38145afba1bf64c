#include "core/Log.hpp"

#include <iostream>

namespace spherule {

Log::Log(std::ostream& out) : out_(out) {}

void Log::info(const std::string& line) { out_ << line << '\n'; }

void Log::warning(const std::string& line)
{
    out_ << "Warning: " << line << '\n';
    if (&out_ != &std::cout && &out_ != &std::cerr) std::cerr << "Warning: " << line << '\n';
}

}  // namespace spherule
