#pragma once
// The SPH Laplacian of Brookshaw (1985) and Cleary & Monaghan (1999) (SPEC.md section 2):
//   (div(c grad f))_a ~ sum_b w_ab (f_a - f_b),  w_ab = c_ab F_ab,
// F_ab = r_ab . grad_a W_ab / (r^2 + eta^2) <= 0 cached on the neighbour list. Heat (paper
// eq. 13: c_ab = V_b k_ab), the approximate PPE (paper eq. 10: c_ab = V_a V_b 4/(rho_a + rho_b),
// the row scaling V_a included) and the laplacian viscous operator (paper eq. 8:
// c_ab = 2 mu_ab V_a V_b, the row scaling m_a included) share it; each forms c_ab in its own
// order, the rounding the outputs were validated with. Inline: these run once per pair.
#include <cstddef>

#include "neighbours/NeighbourList.hpp"
#include "operators/PairMatrix.hpp"

namespace spherule {

// w_ab = c_ab F_ab (<= 0 for c_ab >= 0).
inline double laplacianWeight(double pairCoefficient, double F) { return pairCoefficient * F; }

// Row a of a scalar (block size 1) system diagonal_a - sum_b w_ab on the diagonal and w_ab
// off it, in the PairMatrix built on this neighbour list: writes the off-diagonals (0 where
// decoupled(b): a known neighbour or a row of its own) and returns the diagonal, for the
// caller to place. weight(q, b) gives w_ab of pair q = (a, b).
template <int Dim, class Weight, class Decoupled>
inline double assembleLaplacianRow(const NeighbourList<Dim>& nl, std::size_t a, PairMatrix& matrix, double diagonal,
                                   const Weight& weight, const Decoupled& decoupled)
{
    double* values = matrix.values();
    for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
        const int b = nl.neighbour[q];
        const double w = weight(q, b);
        diagonal -= w;
        values[matrix.pairSlot(q, 0, 0)] = decoupled(b) ? 0.0 : w;
    }
    return diagonal;
}

}  // namespace spherule
