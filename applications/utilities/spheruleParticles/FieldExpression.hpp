#pragma once
// An initial field of particleDict (CASES.md "system/particleDict"): a constant or a muparser
// expression in x y z (and pi), compiled once, its errors located at the entry.
#include <muParser.h>

#include <string>

namespace spherule {

class Dictionary;

class FieldExpression {
public:
    // Compiles `text`, the value of `key` in `dict`: a syntax error is reported now, before
    // any particle is made. `dict` must outlive the expression (later errors cite it).
    FieldExpression(const Dictionary& dict, const std::string& key, const std::string& text);
    // The value at (x, y, z); a value that is not finite is an error.
    double operator()(double x, double y, double z);

private:
    mu::Parser parser_;
    double x_ = 0, y_ = 0, z_ = 0;
    std::string key_;
    const Dictionary* dict_ = nullptr;
};

}  // namespace spherule
