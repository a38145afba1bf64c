#pragma once
// constant/surfaceProperties (CASES.md settings table): the strength of the pairwise
// cohesion of SPEC.md section 8, given as a physical sigma (N/m, calibrated to the pair
// strength s) or as the raw s, the wetting of the solid (contact angle or s_ls/s_ll), the
// solid-solid strength and the cutoff H. Read with located, dimension-checked errors.
#include <filesystem>
#include <optional>

#include "core/Error.hpp"

namespace spherule {

struct SurfaceProperties {
    std::optional<double> sigma;         // N/m, the user's surface tension
    std::optional<double> s;             // expert: raw liquid-liquid pair strength (N in 3D, N/m in 2D)
    std::optional<double> contactAngle;  // degrees, in (0, 180)
    std::optional<double> sRatio;        // s_ls / s_ll
    double sSolidRatio = 1.0;            // s_ss / s_ll
    std::optional<double> cutoff;        // H (m); default the kernel support radius
    SourceLocation where;                // of the file

    // s_ls / s_ll: from sRatio, else from the contact angle, cos(theta) = 2 s_ls/s_ll - 1
    // (SPEC.md section 8; 90 degrees by default).
    double liquidSolidRatio() const;
};

// Reads caseDir/constant/surfaceProperties (surfaceTension is on). The pairs come from the
// kernel's neighbour list, so a cutoff beyond the kernel support radius is refused.
SurfaceProperties readSurfaceProperties(const std::filesystem::path& caseDir, double kernelSupport);

// SPEC.md section 8: sigma = C_d s n^2 H^(d+2), n = dx^-d, with C_3 = 0.04236, C_2 = 0.04757
// (uniform number density, sharp interface). Returns sigma / s.
double sigmaPerPairStrength(int dimension, double dx, double cutoff);

}  // namespace spherule
