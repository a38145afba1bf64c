// The kernel-corrected gradient and divergence (Bonet & Lok 1999; SPEC.md section 5) exact for
// linear fields on a perturbed lattice, the corrected symmetric gradient exact for a linear
// field in a perfect lattice's interior, and the symmetric gradient the negative M-adjoint of
// the divergence (what makes the exact projection's G^T M G the right operator).
#include <gtest/gtest.h>

#include <random>

#include "OperatorTestLattice.hpp"
#include "operators/Divergence.hpp"
#include "operators/Gradient.hpp"

namespace spherule {
namespace {

using test::OperatorLattice;

const Vec<2> slope(0.7, -1.9);
double linear(const Vec<2>& x) { return 2.0 + slope.dot(x); }

TEST(KernelGradient, CorrectedDifferenceGradientIsExactForLinearFieldsOnAPerturbedLattice)
{
    OperatorLattice lattice(0.2);
    KernelGradient<2> gradient(true);
    gradient.update(lattice.neighbours, lattice.volume);
    const auto& nl = lattice.neighbours;
    for (std::size_t a = 0; a < lattice.x.size(); ++a) {
        Vec<2> g = Vec<2>::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            g += lattice.volume[b] * (linear(lattice.x[b]) - linear(lattice.x[a])) * gradient(a, nl.gradW[q]);
        }
        EXPECT_NEAR((g - slope).norm(), 0.0, 1e-10) << "particle " << a;
    }
}

TEST(KernelGradient, UncorrectedIsTheKernelGradient)
{
    OperatorLattice lattice(0.2);
    KernelGradient<2> gradient(false);
    gradient.update(lattice.neighbours, lattice.volume);
    const Vec<2> gradW(0.3, -4.0);
    EXPECT_EQ(gradient(5, gradW), gradW);
}

TEST(Divergence, CorrectedIsExactForLinearFieldsOnAPerturbedLattice)
{
    OperatorLattice lattice(0.2);
    KernelGradient<2> gradient(true);
    gradient.update(lattice.neighbours, lattice.volume);
    Eigen::Matrix2d A;
    A << 0.4, -1.1, 2.3, 0.9;  // div(A x + c) = tr A = 1.3
    std::vector<Vec<2>> U;
    for (const auto& x : lattice.x) U.push_back(A * x + Vec<2>(0.5, -0.2));
    const auto sph = lattice.operands(gradient);
    for (std::size_t a = 0; a < U.size(); ++a) EXPECT_NEAR(divergence(sph, a, U), A.trace(), 1e-9) << "particle " << a;
}

// Without the correction the interior value carries the lattice sum M = sum_b V_b r_ba grad W^T
// != I (2.6% at h = 1.3 dx): one value at every interior particle, within a few per cent.
TEST(Divergence, UncorrectedIsUniformAndCloseForLinearFieldsInAPerfectLatticeInterior)
{
    OperatorLattice lattice(0.0);
    KernelGradient<2> gradient(false);
    std::vector<Vec<2>> U;
    for (const auto& x : lattice.x) U.push_back(Vec<2>(3.0 * x.x(), -1.0 * x.y()));  // divergence 2
    const auto sph = lattice.operands(gradient);
    std::vector<double> interior;
    for (std::size_t a = 0; a < U.size(); ++a)
        if (lattice.interior(a)) interior.push_back(divergence(sph, a, U));
    ASSERT_FALSE(interior.empty());
    for (const double div : interior) {
        EXPECT_NEAR(div, interior.front(), 1e-10);
        EXPECT_NEAR(div, 2.0, 5e-2 * 2.0);
    }
}

TEST(SymmetricGradient, CorrectedIsExactForLinearFieldsInAPerfectLatticeInterior)
{
    OperatorLattice lattice(0.0);
    KernelGradient<2> gradient(true);
    gradient.update(lattice.neighbours, lattice.volume);
    std::vector<double> q;
    for (const auto& x : lattice.x) q.push_back(linear(x));
    const auto sph = lattice.operands(gradient);
    const double rho = lattice.density[0];
    int checked = 0;
    for (std::size_t a = 0; a < q.size(); ++a) {
        if (!lattice.interior(a)) continue;
        // (grad q / rho)_a with uniform rho: grad q / rho.
        EXPECT_NEAR((rho * symmetricGradient(sph, a, q) - slope).norm(), 0.0, 1e-9) << "particle " << a;
        ++checked;
    }
    EXPECT_GT(checked, 0);
}

// sum_a m_a u_a . (G q)_a = -sum_a V_a q_a div(u)_a for any u, q (uniform rho), with or without
// the correction, on any arrangement.
TEST(SymmetricGradient, IsTheNegativeAdjointOfTheDivergence)
{
    OperatorLattice lattice(0.25);
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Vec<2>> U(lattice.x.size());
    std::vector<double> q(lattice.x.size());
    for (std::size_t a = 0; a < U.size(); ++a) {
        U[a] = Vec<2>(unit(gen), unit(gen));
        q[a] = unit(gen);
    }
    for (const bool corrected : {false, true}) {
        KernelGradient<2> gradient(corrected);
        gradient.update(lattice.neighbours, lattice.volume);
        const auto sph = lattice.operands(gradient);
        double gradientSide = 0, divergenceSide = 0, scale = 0;
        for (std::size_t a = 0; a < U.size(); ++a) {
            const double term = lattice.mass[a] * U[a].dot(symmetricGradient(sph, a, q));
            gradientSide += term;
            divergenceSide -= lattice.volume[a] * q[a] * divergence(sph, a, U);
            scale += std::abs(term);
        }
        EXPECT_NEAR(gradientSide, divergenceSide, 1e-12 * scale) << (corrected ? "corrected" : "uncorrected");
    }
}

}  // namespace
}  // namespace spherule
