// The calibration integrals of the pair-force profiles (SPEC.md section 8): sigma / (s n^2
// H^(d+2)) and the cohesion offset per sigma/H, against the closed forms of the cosine profile
// (the values SPEC.md derives) and independent quadratures of the tapered one.
#include <cmath>

#include <gtest/gtest.h>

#include "physics/surfaceTension/SurfaceProperties.hpp"

namespace spherule {
namespace {

TEST(PairProfile, CalibrationConstants)
{
    // cosine: 2D -(1/3) int_0^1 cos(3 pi x/2) x^3 dx = 0.0475678, 3D -(pi/8) int cos x^4 dx =
    // 0.0423574 (SPEC.md's 0.04757, 0.04236; offsets 6.38, 7.06); tapered by scipy quad.
    const struct {
        PairProfile profile;
        int dimension;
        double sigmaPerStrength, offset;
    } expected[] = {{PairProfile::cosine, 2, 0.0475678, 6.376},
                    {PairProfile::cosine, 3, 0.0423574, 7.056},
                    {PairProfile::taperedCosine, 2, 0.0097571, 7.061},
                    {PairProfile::taperedCosine, 3, 0.0076243, 8.041}};
    for (const auto& e : expected) {
        const auto c = pairProfileConstants(e.profile, e.dimension);
        EXPECT_NEAR(c.sigmaPerStrength, e.sigmaPerStrength, 1e-6) << pairProfileName(e.profile) << " " << e.dimension << "D";
        EXPECT_NEAR(c.offsetBySigmaPerH, e.offset, 2e-3) << pairProfileName(e.profile) << " " << e.dimension << "D";
    }
}

TEST(PairProfile, SigmaScalesAsHToTheDPlus2)
{
    // sigma = C s n^2 H^(d+2), n = dx^-d: doubling H at fixed dx multiplies sigma/s by 2^(d+2).
    for (int d : {2, 3}) {
        const double a = sigmaPerPairStrength(PairProfile::taperedCosine, d, 0.1, 0.4);
        const double b = sigmaPerPairStrength(PairProfile::taperedCosine, d, 0.1, 0.8);
        EXPECT_NEAR(b / a, std::pow(2.0, d + 2), 1e-12);
    }
}

}  // namespace
}  // namespace spherule
