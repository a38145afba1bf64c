#pragma once
// The exact projection's operator (SPEC.md section 5): with G the symmetric pressure gradient
// as a matrix ((G p)_a = sum_b m_b (p_a/rho_a^2 L_a^T + p_b/rho_b^2 L_b^T) grad_a W_ab,
// Gradient.hpp) and M = diag(m), A = G^T M G, assembled as B^T B with B = M^(1/2) G, and the
// right-hand side G^T M u / dt. G^T M u^{n+1} = 0 is, for uniform rho, V_a div(u^{n+1})_a = 0
// (the SPH divergence is the negative M-adjoint of G).
#include <cstddef>
#include <vector>

#include <Eigen/SparseCore>

#include "operators/KernelGradient.hpp"
#include "operators/PairMatrix.hpp"

namespace spherule {

template <int Dim>
class ExactProjectionMatrix {
public:
    // B = M^(1/2) G without the pinned particle's column and rows (pinned >= N: none) and
    // A = B^T B. Checkerboard pressure modes have G p = 0: a relative 1e-10 of A's largest
    // diagonal is added to its diagonal, and the pinned row and column keep only that
    // largest diagonal.
    void assemble(const SphOperands<Dim>& sph, std::size_t pinned);
    // rhs = B^T M^(1/2) U / dt = G^T M U / dt (U the N particle velocities).
    void rightHandSide(const std::vector<Vec<Dim>>& U, const std::vector<double>& mass, double dt, Eigen::VectorXd& rhs);

    const SparseMatrix& matrix() const { return matrix_; }  // A = G^T M G

private:
    std::vector<Eigen::Triplet<double>> triplets_;           // of B
    Eigen::SparseMatrix<double, Eigen::RowMajor> scaledGradient_;  // B = M^(1/2) G
    SparseMatrix matrix_;                                    // G^T M G
    Eigen::VectorXd scaledVelocity_;                         // M^(1/2) u / dt
};

extern template class ExactProjectionMatrix<2>;
extern template class ExactProjectionMatrix<3>;

}  // namespace spherule
