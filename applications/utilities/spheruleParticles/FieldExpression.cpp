#include "FieldExpression.hpp"

#include <cmath>

#include "io/Dictionary.hpp"

namespace spherule {

FieldExpression::FieldExpression(const Dictionary& dict, const std::string& key, const std::string& text)
{
    parser_.DefineVar("x", &x_);
    parser_.DefineVar("y", &y_);
    parser_.DefineVar("z", &z_);
    parser_.DefineConst("pi", M_PI);
    try {
        parser_.SetExpr(text);
        parser_.Eval();  // compile now: report syntax errors before any particle is made
    } catch (const mu::Parser::exception_type& e) {
        throw dict.error(key, "invalid expression \"" + text + "\": " + e.GetMsg());
    }
    key_ = key;
    dict_ = &dict;
}

double FieldExpression::operator()(double x, double y, double z)
{
    x_ = x;
    y_ = y;
    z_ = z;
    double v;
    try {
        v = parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
        throw dict_->error(key_, "cannot evaluate: " + e.GetMsg());
    }
    if (!std::isfinite(v))
        throw dict_->error(key_, "evaluates to a non-finite value at (" + std::to_string(x) + " " +
                                     std::to_string(y) + " " + std::to_string(z) + ")");
    return v;
}

}  // namespace spherule
