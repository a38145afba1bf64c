// The Brookshaw / Cleary-Monaghan Laplacian (SPEC.md section 2): 2 sum_b V_b F_ab (f_a - f_b)
// of a quadratic in a perfect lattice's interior, and its row assembly into a PairMatrix.
#include <gtest/gtest.h>

#include "OperatorTestLattice.hpp"
#include "operators/Laplacian.hpp"

namespace spherule {
namespace {

using test::OperatorLattice;

double quadratic(const Vec<2>& x) { return 1.5 * x.x() * x.x() - 0.5 * x.x() * x.y() + 2.5 * x.y() * x.y(); }
constexpr double quadraticLaplacian = 2 * 1.5 + 2 * 2.5;

// c_ab = 2 V_b: unit conductivity (heat's 4 k_a k_b / (k_a + k_b) = 2 for k = 1).
double laplacianAt(const OperatorLattice& lattice, std::size_t a, const std::vector<double>& f)
{
    const auto& nl = lattice.neighbours;
    double sum = 0;
    for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
        const int b = nl.neighbour[q];
        sum += laplacianWeight(2.0 * lattice.volume[b], nl.F[q]) * (f[a] - f[b]);
    }
    return sum;
}

// The interior value is one constant (translation invariance), within the lattice sum's
// few per cent of lap f (3.7% at h = 1.3 dx, eta^2 = 0.01 h^2), and a linear field has none.
TEST(Laplacian, OfAQuadraticInAPerfectLatticeInterior)
{
    OperatorLattice lattice(0.0);
    std::vector<double> f, g;
    for (const auto& x : lattice.x) {
        f.push_back(quadratic(x));
        g.push_back(1.0 + 2.0 * x.x() - 3.0 * x.y());
    }
    std::vector<double> interior;
    for (std::size_t a = 0; a < f.size(); ++a) {
        if (!lattice.interior(a)) continue;
        interior.push_back(laplacianAt(lattice, a, f));
        EXPECT_NEAR(laplacianAt(lattice, a, g), 0.0, 1e-9) << "particle " << a;
    }
    ASSERT_FALSE(interior.empty());
    for (const double lap : interior) {
        EXPECT_NEAR(lap, interior.front(), 1e-9 * quadraticLaplacian);
        EXPECT_NEAR(lap, quadraticLaplacian, 5e-2 * quadraticLaplacian);
    }
}

TEST(Laplacian, RowAssemblyReproducesTheOperatorAndDecouplesRows)
{
    OperatorLattice lattice(0.2);
    const auto& nl = lattice.neighbours;
    const std::size_t n = lattice.x.size();
    const std::size_t decoupledParticle = 7;
    PairMatrix matrix;
    ASSERT_TRUE(matrix.build(nl.offset, nl.neighbour, 1));
    const double base = 3.0;
    for (std::size_t a = 0; a < n; ++a) {
        const auto weight = [&](std::int64_t q, int b) { return laplacianWeight(2.0 * lattice.volume[b], nl.F[q]); };
        const auto decoupled = [&](int b) { return static_cast<std::size_t>(b) == decoupledParticle; };
        matrix.values()[matrix.diagonalSlot(a, 0, 0)] = assembleLaplacianRow(nl, a, matrix, base, weight, decoupled);
    }
    std::vector<double> f;
    Eigen::VectorXd fv(static_cast<Eigen::Index>(n));
    for (std::size_t a = 0; a < n; ++a) fv[static_cast<Eigen::Index>(a)] = quadratic(lattice.x[a]);
    f.assign(fv.data(), fv.data() + n);
    // Row a's values sit in column a (PairMatrix.hpp): the operator is the transpose.
    const Eigen::VectorXd product = matrix.matrix().transpose() * fv;
    for (std::size_t a = 0; a < n; ++a) {
        // (A f)_a = base f_a - sum_b w_ab (f_a - f_b), less the dropped coupling to the decoupled particle.
        double expected = base * f[a] - laplacianAt(lattice, a, f);
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q)
            if (static_cast<std::size_t>(nl.neighbour[q]) == decoupledParticle)
                expected -= laplacianWeight(2.0 * lattice.volume[decoupledParticle], nl.F[q]) * f[decoupledParticle];
        EXPECT_NEAR(product[static_cast<Eigen::Index>(a)], expected, 1e-9 * std::abs(f[a]) + 1e-9) << "particle " << a;
    }
}

}  // namespace
}  // namespace spherule
