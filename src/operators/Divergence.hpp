#pragma once
// The SPH divergence (SPEC.md section 2): div(u)_a = (1/rho_a) sum_b m_b (u_b - u_a) . grad_a W_ab;
// with the kernel-gradient correction (SPEC.md section 5) tr(sum_b V_b (u_b - u_a) grad W^T L_a)
// = sum_b V_b (u_b - u_a) . L_a^T grad W, exact for a linear u on any particle arrangement.
// Inline: it runs once per particle in the hot loops.
#include <cstddef>
#include <vector>

#include "operators/KernelGradient.hpp"

namespace spherule {

template <int Dim>
inline double divergence(const SphOperands<Dim>& sph, std::size_t a, const std::vector<Vec<Dim>>& U)
{
    const auto& nl = sph.neighbours;
    const auto& m = sph.mass;
    const auto& correctedGradient = sph.kernelGradient;
    double div = 0;
    for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
        const int b = nl.neighbour[q];
        div += m[b] * (U[b] - U[a]).dot(correctedGradient(a, nl.gradW[q]));
    }
    return div / sph.density[a];
}

}  // namespace spherule
