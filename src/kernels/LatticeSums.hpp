#pragma once
// Reference sums about a particle of a synthetic perfect square (2D) / cubic (3D) lattice of
// spacing dx, over the full kernel support. They give the free-surface references K_ref and
// kappa_ref of SPEC.md section 3 for any kernel, h/dx and eta; the continuous integral is
// offered for comparison only and must never stand in for them (SPEC.md section 1).
#include "kernels/Kernel.hpp"

namespace spherule {

template <int Dim>
struct LatticeSums {
    // K_ref = sum_{b != a} dx^d F_ab, F_ab = r_ab . grad_a W_ab / (r^2 + eta2) (SPEC.md 0, 3).
    static double sumF(const Kernel<Dim>& kernel, double dx, double eta2);
    // kappa_ref = sum_{b != a} V 4/(rho + rho) F_ab = (2/rho) K_ref for a uniform density rho.
    static double kappaRef(const Kernel<Dim>& kernel, double dx, double eta2, double rho);
    // sum_{b != a} dx^d W_ab (self term excluded).
    static double sumW(const Kernel<Dim>& kernel, double dx);
    // Shepard sum sum_b dx^d W_ab including the self term b = a.
    static double shepard(const Kernel<Dim>& kernel, double dx);
    // Half the lattice Brookshaw Laplacian of x^2 at a lattice particle at the origin:
    // (1/2) 2 sum_b dx^d (x_a^2 - x_b^2) F_ab = -sum_b dx^d x_b^2 F_ab (exact: 1).
    static double laplacianSecondMomentFactor(const Kernel<Dim>& kernel, double dx, double eta2);
    // Continuous full-support integral of F (eta = 0): -2 pi W(0) in 2D,
    // -4 pi int_0^R W dr in 3D (SPEC.md section 1). Reference only.
    static double continuousIntegralF(const Kernel<Dim>& kernel);
};

extern template struct LatticeSums<2>;
extern template struct LatticeSums<3>;

}  // namespace spherule
