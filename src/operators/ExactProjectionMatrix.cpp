#include "operators/ExactProjectionMatrix.hpp"

#include <algorithm>
#include <cmath>

namespace spherule {

template <int Dim>
void ExactProjectionMatrix<Dim>::assemble(const SphOperands<Dim>& sph, std::size_t pinned)
{
    const auto& nl = sph.neighbours;
    const auto& m = sph.mass;
    const auto& rho = sph.density;
    const auto& correctedGradient = sph.kernelGradient;
    const std::size_t n = nl.particles();
    triplets_.clear();
    triplets_.reserve(static_cast<std::size_t>(Dim) * (nl.pairs() + n));
    for (std::size_t a = 0; a < n; ++a) {
        // Rows scaled by sqrt(m_a): B = M^(1/2) G, B^T B = G^T M G.
        const double scale = std::sqrt(m[a]);
        Vec<Dim> diagonal = Vec<Dim>::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            diagonal += m[b] / (rho[a] * rho[a]) * correctedGradient(a, nl.gradW[q]);
            if (static_cast<std::size_t>(b) == pinned) continue;
            const Vec<Dim> entry = scale * m[b] / (rho[b] * rho[b]) * correctedGradient(b, nl.gradW[q]);
            for (int d = 0; d < Dim; ++d)
                triplets_.emplace_back(static_cast<int>(a) * Dim + d, b, entry[d]);
        }
        if (a == pinned) continue;
        for (int d = 0; d < Dim; ++d)
            triplets_.emplace_back(static_cast<int>(a) * Dim + d, static_cast<int>(a), scale * diagonal[d]);
    }
    const auto rows = static_cast<Eigen::Index>(n) * Dim, columns = static_cast<Eigen::Index>(n);
    scaledGradient_.resize(rows, columns);
    scaledGradient_.setFromTriplets(triplets_.begin(), triplets_.end());
    matrix_ = SparseMatrix(scaledGradient_.transpose()) * scaledGradient_;
    // Checkerboard pressure modes have G p = 0 (they do not move anything): a relative
    // 1e-10 of the diagonal keeps the preconditioner's factorisation defined.
    double maxDiagonal = 0;
    for (Eigen::Index i = 0; i < columns; ++i) maxDiagonal = std::max(maxDiagonal, matrix_.coeff(i, i));
    for (Eigen::Index i = 0; i < columns; ++i) matrix_.coeffRef(i, i) += 1e-10 * maxDiagonal;
    const auto pin = static_cast<Eigen::Index>(pinned);
    if (pinned < n) matrix_.coeffRef(pin, pin) = maxDiagonal;
    matrix_.makeCompressed();
}

template <int Dim>
void ExactProjectionMatrix<Dim>::rightHandSide(const std::vector<Vec<Dim>>& U, const std::vector<double>& m, double dt,
                                               Eigen::VectorXd& rhs)
{
    const std::size_t n = U.size();
    scaledVelocity_.resize(static_cast<Eigen::Index>(n) * Dim);
    for (std::size_t a = 0; a < n; ++a)
        for (int d = 0; d < Dim; ++d)
            scaledVelocity_[static_cast<Eigen::Index>(a) * Dim + d] = std::sqrt(m[a]) * U[a][d] / dt;
    rhs = scaledGradient_.transpose() * scaledVelocity_;
}

template class ExactProjectionMatrix<2>;
template class ExactProjectionMatrix<3>;

}  // namespace spherule
