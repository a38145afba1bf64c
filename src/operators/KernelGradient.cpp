#include "operators/KernelGradient.hpp"

#include <Eigen/LU>

namespace spherule {

// Kernel-gradient correction (Bonet & Lok 1999; SPEC.md section 5): M_a = sum_b V_b (r_b - r_a)
// grad_a W_ab^T, L_a = M_a^-1, so that sum_b V_b (f_b - f_a) L_a^T grad W is exact for a linear f
// on any particle arrangement. A near-singular M (a particle with few neighbours) keeps L = I.
template <int Dim>
void KernelGradient<Dim>::update(const NeighbourList<Dim>& nl, const std::vector<double>& V)
{
    if (!corrected_) return;
    const std::size_t n = nl.particles();
    correction_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        Matrix M = Matrix::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q)
            M -= V[nl.neighbour[q]] * nl.rab[q] * nl.gradW[q].transpose();
        const double det = M.determinant();
        correction_[a] = det > 1e-3 ? Matrix(M.inverse()) : Matrix(Matrix::Identity());
    }
}

template class KernelGradient<2>;
template class KernelGradient<3>;

}  // namespace spherule
