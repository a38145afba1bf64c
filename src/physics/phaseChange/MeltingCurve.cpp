#include "physics/phaseChange/MeltingCurve.hpp"

#include <algorithm>
#include <cmath>

namespace spherule {

// Wendland C2 in 1D: (1 - q)^3 (1 + 3q) on q = |x|/dT <= 1 integrates to 4/5 dT.
double MeltingCurve::bandKernel(double x) const
{
    const double q = std::abs(x) / dT;
    if (q >= 1) return 0;
    const double r = 1 - q;
    return 1.25 / dT * r * r * r * (1 + 3 * q);
}

double MeltingCurve::smoothFraction(double T) const
{
    const double s = (T - Tm) / dT;
    if (s <= -1) return 0;
    if (s >= 1) return 1;
    const double q = std::abs(s);
    // 5/4 times the integral of 1 - 6q^2 + 8q^3 - 3q^4 from 0 to q.
    const double half = 1.25 * q * (1 + q * q * (-2 + q * (2 - 0.6 * q)));
    return s >= 0 ? 0.5 + half : 0.5 - half;
}

double MeltingCurve::linearFraction(double T) const
{
    return std::clamp((T - Tm + dT) / (2 * dT), 0.0, 1.0);
}

double MeltingCurve::sensibleEnthalpy(double T) const
{
    const double lower = Tm - dT, upper = Tm + dT;
    if (T <= lower) return Cs * T;
    const double atLower = Cs * lower;
    if (T <= upper) return atLower + Cm() * (T - lower);
    return atLower + Cm() * 2 * dT + Cl * (T - upper);
}

double MeltingCurve::enthalpy(double T) const { return sensibleEnthalpy(T) + L * linearFraction(T); }

double MeltingCurve::temperature(double H) const
{
    const double lower = Tm - dT, upper = Tm + dT;
    const double Hlower = Cs * lower;
    if (H <= Hlower) return H / Cs;
    const double Hupper = Hlower + Cm() * 2 * dT + L;
    if (H <= Hupper) return lower + (H - Hlower) / (Cm() + L / (2 * dT));
    return upper + (H - Hupper) / Cl;
}

double MeltingCurve::apparentCapacity(double T) const
{
    if (T < Tm - dT) return Cs;
    if (T > Tm + dT) return Cl;
    return Cm() + L / (2 * dT);
}

double MeltingCurve::sensibleCapacity(double T) const
{
    if (T < Tm - dT) return Cs;
    if (T > Tm + dT) return Cl;
    return Cm();
}

}  // namespace spherule
