#pragma once
// The kernel gradient the SPH gradient and divergence sum with: grad_a W_ab, or with the
// kernel-gradient correction (Bonet & Lok 1999; SPEC.md section 5) L_a^T grad_a W_ab, where
// M_a = sum_b V_b (r_b - r_a) grad_a W_ab^T and L_a = M_a^-1, so that sum_b V_b (f_b - f_a)
// L_a^T grad W is exact for a linear f on any particle arrangement.
#include <cstddef>
#include <vector>

#include "core/Types.hpp"
#include "neighbours/NeighbourList.hpp"

namespace spherule {

template <int Dim>
class KernelGradient {
public:
    using Matrix = Eigen::Matrix<double, Dim, Dim>;

    explicit KernelGradient(bool corrected) : corrected_(corrected) {}

    // L_a from the neighbour list and volume[a] = m_a / rho_a (corrected only; else a no-op).
    // A near-singular M (a particle with few neighbours) keeps L = I.
    void update(const NeighbourList<Dim>& neighbours, const std::vector<double>& volume);

    // L_c^T grad W (corrected), else grad W: c is the particle whose correction applies.
    Vec<Dim> operator()(std::size_t c, const Vec<Dim>& gradW) const
    {
        return corrected_ ? Vec<Dim>(correction_[c].transpose() * gradW) : gradW;
    }

    bool corrected() const { return corrected_; }
    const Matrix& correction(std::size_t a) const { return correction_[a]; }  // L_a (after update)

private:
    bool corrected_;
    std::vector<Matrix> correction_;  // L_a = M_a^-1
};

// What the mass-weighted SPH sums of Gradient.hpp and Divergence.hpp read: the neighbour
// list, m, rho and the kernel gradient. References only: make one per sweep.
template <int Dim>
struct SphOperands {
    const NeighbourList<Dim>& neighbours;
    const std::vector<double>& mass;
    const std::vector<double>& density;
    const KernelGradient<Dim>& kernelGradient;
};

extern template class KernelGradient<2>;
extern template class KernelGradient<3>;

}  // namespace spherule
