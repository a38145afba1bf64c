#pragma once
// The symmetric SPH gradient (paper eq. 5; SPEC.md sections 2, 5):
//   (grad q / rho)_a = sum_b m_b (q_a/rho_a^2 L_a^T + q_b/rho_b^2 L_b^T) grad_a W_ab,
// L = I without the kernel-gradient correction (KernelGradient.hpp). With the correction it
// is the negative adjoint of the corrected divergence (Divergence.hpp), which makes the
// exact projection's G^T M G symmetric. Inline: it runs once per particle in the hot loops.
#include <cstddef>
#include <vector>

#include "operators/KernelGradient.hpp"

namespace spherule {

template <int Dim>
inline Vec<Dim> symmetricGradient(const SphOperands<Dim>& sph, std::size_t a, const std::vector<double>& q)
{
    const auto& nl = sph.neighbours;
    const auto& m = sph.mass;
    const auto& rho = sph.density;
    const auto& correctedGradient = sph.kernelGradient;
    Vec<Dim> g = Vec<Dim>::Zero();
    const double qa = q[a] / (rho[a] * rho[a]);
    for (auto k = nl.offset[a]; k < nl.offset[a + 1]; ++k) {
        const int b = nl.neighbour[k];
        g += m[b] * (qa * correctedGradient(a, nl.gradW[k]) + q[b] / (rho[b] * rho[b]) * correctedGradient(b, nl.gradW[k]));
    }
    return g;
}

}  // namespace spherule
