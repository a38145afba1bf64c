#include "physics/surfaceTension/SurfaceProperties.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/Format.hpp"
#include "physics/CaseSettings.hpp"

namespace spherule {

namespace {
// int_0^1 f(x) x^k dx by composite Simpson on 2000 panels (f is smooth on [0, 1]).
double profileMoment(PairProfile profile, int k)
{
    const int panels = 2000;
    const double step = 1.0 / panels;
    double sum = 0;
    for (int i = 0; i <= panels; ++i) {
        const double x = i * step;
        const double weight = (i == 0 || i == panels) ? 1 : (i % 2 ? 4 : 2);
        sum += weight * pairProfileShape(profile, x) * std::pow(x, k);
    }
    return sum * step / 3;
}
}  // namespace

PairProfileConstants pairProfileConstants(PairProfile profile, int dimension)
{
    const double pi = std::numbers::pi;
    if (dimension == 3) {
        const double sigma = -pi / 8 * profileMoment(profile, 4);
        return {sigma, -2 * pi / 3 * profileMoment(profile, 3) / sigma};
    }
    const double sigma = -profileMoment(profile, 3) / 3;
    return {sigma, -pi / 2 * profileMoment(profile, 2) / sigma};
}

const char* pairProfileName(PairProfile profile)
{
    return profile == PairProfile::cosine ? "cosine" : "taperedCosine";
}

double SurfaceProperties::liquidSolidRatio() const
{
    if (sRatio) return *sRatio;
    const double theta = (contactAngle ? *contactAngle : 90.0) * std::numbers::pi / 180.0;
    return 0.5 * (std::cos(theta) + 1.0);  // cos(theta) = 2 s_ls/s_ll - 1 (SPEC.md section 8)
}

SurfaceProperties readSurfaceProperties(const std::filesystem::path& caseDir, double dx)
{
    const Dictionary dict = readCaseDictionary(caseDir, "constant/surfaceProperties");
    dict.checkKeywords({"sigma", "s", "contactAngle", "sRatio", "sSolidRatio", "cutoff", "cutoffByDx", "profile"});
    SurfaceProperties p;
    p.where = dict.where();
    p.profileGiven = dict.found("profile");
    p.profile = dict.getChoiceOr("profile", {"taperedCosine", "cosine"}, "taperedCosine") == "cosine"
                    ? PairProfile::cosine
                    : PairProfile::taperedCosine;

    if (dict.found("sigma") && dict.found("s"))
        throw dict.error("s", "give either sigma (N/m, calibrated) or the raw pair strength s, not both");
    if (dict.found("sigma")) {
        p.sigma = dict.getScalar("sigma", dim::surfaceTension);
        if (!(*p.sigma > 0)) throw dict.error("sigma", "must be positive, got " + formatNumber(*p.sigma));
    } else if (dict.found("s")) {
        p.s = dict.getScalar("s", dim::any);
        if (!(*p.s > 0)) throw dict.error("s", "must be positive, got " + formatNumber(*p.s));
    } else {
        throw dict.error("sigma", "missing required entry: the surface tension (N/m) or the raw pair strength s "
                                  "(surfaceTension is on)");
    }

    if (dict.found("contactAngle") && dict.found("sRatio"))
        throw dict.error("sRatio", "give either contactAngle (degrees) or sRatio (s_ls/s_ll), not both");
    if (dict.found("contactAngle")) {
        p.contactAngle = dict.getScalar("contactAngle", dim::angle);
        if (!(*p.contactAngle > 0 && *p.contactAngle < 180))
            throw dict.error("contactAngle",
                             "must lie strictly between 0 and 180 degrees, got " + formatNumber(*p.contactAngle));
    }
    if (dict.found("sRatio")) {
        p.sRatio = dict.getScalar("sRatio", dim::none);
        if (!(*p.sRatio >= 0)) throw dict.error("sRatio", "must not be negative, got " + formatNumber(*p.sRatio));
    }
    p.sSolidRatio = dict.getScalarOr("sSolidRatio", p.sSolidRatio, dim::none);
    if (!(p.sSolidRatio >= 0))
        throw dict.error("sSolidRatio", "must not be negative, got " + formatNumber(p.sSolidRatio));
    if (dict.found("cutoff")) {
        p.cutoff = dict.getScalar("cutoff", dim::length);
        if (!(*p.cutoff > 0)) throw dict.error("cutoff", "must be positive, got " + formatNumber(*p.cutoff));
    }
    if (dict.found("cutoffByDx")) {
        if (p.cutoff) throw dict.error("cutoffByDx", "give either cutoff (m) or cutoffByDx (H/dx), not both");
        const double byDx = dict.getScalar("cutoffByDx", dim::none);
        if (!(byDx > 0)) throw dict.error("cutoffByDx", "must be positive, got " + formatNumber(byDx));
        p.cutoff = byDx * dx;
    }
    return p;
}

double sigmaPerPairStrength(PairProfile profile, int dimension, double dx, double cutoff)
{
    // SPEC.md section 8 (derived: the Kirkwood-Buff integral of the pair force across a plane).
    const double n = std::pow(dx, -dimension);
    return pairProfileConstants(profile, dimension).sigmaPerStrength * n * n * std::pow(cutoff, dimension + 2);
}

}  // namespace spherule
