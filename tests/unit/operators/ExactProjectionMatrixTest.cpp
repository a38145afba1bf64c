// The exact projection's G^T M G (operators/ExactProjectionMatrix.hpp) against the symmetric
// gradient it is built from: q^T A q = sum_a m_a |(G q)_a|^2 (plus the 1e-10 regularisation)
// and q . rhs = sum_a m_a (G q)_a . u_a / dt, with and without the kernel correction.
#include <gtest/gtest.h>

#include <random>

#include "OperatorTestLattice.hpp"
#include "operators/ExactProjectionMatrix.hpp"
#include "operators/Gradient.hpp"

namespace spherule {
namespace {

using test::OperatorLattice;

TEST(ExactProjectionMatrix, IsTheMassWeightedGramianOfTheSymmetricGradient)
{
    OperatorLattice lattice(0.2);
    const std::size_t n = lattice.x.size();
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> q(n);
    std::vector<Vec<2>> U(n);
    Eigen::VectorXd qv(static_cast<Eigen::Index>(n));
    for (std::size_t a = 0; a < n; ++a) {
        qv[static_cast<Eigen::Index>(a)] = q[a] = unit(gen);
        U[a] = Vec<2>(unit(gen), unit(gen));
    }
    const double dt = 0.5;
    for (const bool corrected : {false, true}) {
        KernelGradient<2> gradient(corrected);
        gradient.update(lattice.neighbours, lattice.volume);
        const auto sph = lattice.operands(gradient);
        ExactProjectionMatrix<2> exact;
        exact.assemble(sph, n);  // nothing pinned
        Eigen::VectorXd rhs;
        exact.rightHandSide(sph, U, dt, rhs);

        double energy = 0, work = 0;
        for (std::size_t a = 0; a < n; ++a) {
            const Vec<2> g = symmetricGradient(sph, a, q);
            energy += lattice.mass[a] * g.squaredNorm();
            work += lattice.mass[a] * g.dot(U[a]) / dt;
        }
        const SparseMatrix& A = exact.matrix();
        double maxDiagonal = 0;
        for (Eigen::Index i = 0; i < A.rows(); ++i) maxDiagonal = std::max(maxDiagonal, A.coeff(i, i));
        const double regularisation = 1e-10 / (1 + 1e-10) * maxDiagonal * qv.squaredNorm();
        EXPECT_NEAR(qv.dot(A * qv), energy + regularisation, 1e-10 * energy) << (corrected ? "corrected" : "");
        EXPECT_NEAR(qv.dot(rhs), work, 1e-10 * std::abs(work) + 1e-12) << (corrected ? "corrected" : "");
        EXPECT_LT((SparseMatrix(A.transpose()) - A).norm(), 1e-12 * A.norm());
    }
}

TEST(ExactProjectionMatrix, ThePinnedParticleKeepsOnlyItsDiagonal)
{
    OperatorLattice lattice(0.2);
    KernelGradient<2> gradient(false);
    const std::size_t pinned = 17;
    ExactProjectionMatrix<2> exact;
    exact.assemble(lattice.operands(gradient), pinned);
    const SparseMatrix& A = exact.matrix();
    const auto pin = static_cast<Eigen::Index>(pinned);
    for (SparseMatrix::InnerIterator it(A, pin); it; ++it) {
        if (it.row() == pin) continue;
        EXPECT_EQ(it.value(), 0.0) << "row " << it.row();
    }
    EXPECT_GT(A.coeff(pin, pin), 0.0);
}

// The matrix-free product (a kept CHOLMOD factor solves with it) equals the formed matrix's,
// pinned particle and regularisation included, on a jittered lattice with the correction.
TEST(ExactProjectionMatrix, ApplyEqualsTheFormedMatrixTimesTheVector)
{
    OperatorLattice lattice(0.2);
    const std::size_t n = lattice.x.size();
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::VectorXd p(static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = unit(gen);
    for (const std::size_t pinned : {n, std::size_t{17}}) {
        KernelGradient<2> gradient(true);
        gradient.update(lattice.neighbours, lattice.volume);
        const auto sph = lattice.operands(gradient);
        ExactProjectionMatrix<2> exact;
        exact.prepare(sph, pinned);
        Eigen::VectorXd y;
        exact.apply(sph, p, y);
        exact.assembleMatrix(sph, true);
        const Eigen::VectorXd formed = exact.matrix() * p;
        EXPECT_LT((y - formed).norm(), 1e-12 * formed.norm()) << "pinned " << pinned;
    }
}

}  // namespace
}  // namespace spherule
