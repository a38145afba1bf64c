#pragma once
// Errors carry where they happened (FILE:LINE[:COL] and the entry path) so that an
// application can print the one format of CASES.md: `FILE:LINE[:COL]: ENTRY: message`.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace spherule {

struct SourceLocation {
    std::string file;  // as the user would type it, relative to the case where possible
    int line = 0;      // 1-based; 0 = unknown
    int column = 0;    // 1-based; 0 = not reported

    bool known() const { return !file.empty(); }
    std::string str() const;  // "file:line[:col]" or "file" or ""
};

class Error : public std::runtime_error {
public:
    // A located error: `where: entry: message` (parts left empty are omitted).
    Error(SourceLocation where, std::string entry, std::string message);
    // An error with no source location (e.g. a numerical failure).
    explicit Error(std::string message);

    const SourceLocation& where() const { return where_; }
    const std::string& entry() const { return entry_; }
    const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string entry_;
    std::string message_;
};

// A numerical failure of the run (a blow-up, a failed solve, a collapsed time step), not bad
// input: the solver writes a failure snapshot before it stops (CASES.md "Output").
// `suspects` are the particle indices the failing model blames while every value is still
// finite (non-finite particles are found from the state itself).
class NumericalFailure : public Error {
public:
    explicit NumericalFailure(std::string message, std::vector<std::size_t> suspects = {});
    const std::vector<std::size_t>& suspects() const { return suspects_; }

private:
    std::vector<std::size_t> suspects_;
};

}  // namespace spherule
