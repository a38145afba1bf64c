// Neighbour search against brute force (PySPH's approach): random and lattice sets, periodic
// and not, 2D and 3D, with the cached pair terms checked against direct evaluation.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "core/Error.hpp"
#include "neighbours/NeighbourList.hpp"

namespace spherule {
namespace {

template <int Dim>
DomainBox<Dim> makeBox(double length, std::array<bool, Dim> periodic) {
    DomainBox<Dim> box;
    box.min = Vec<Dim>::Constant(-0.5 * length);
    box.max = Vec<Dim>::Constant(0.5 * length);
    box.periodic = periodic;
    return box;
}

// Uniform in the box, plus particles hugging (and slightly crossing) every face.
template <int Dim>
std::vector<Vec<Dim>> randomSet(int n, const DomainBox<Dim>& box, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = box.min[d] + unit(gen) * (box.max[d] - box.min[d]);
    const double eps = 1e-12;
    for (int k = 0; k < std::min(n, 8 * Dim); ++k) {
        const int d = k % Dim;
        const double pick[4] = {box.min[d] + eps, box.max[d] - eps, box.min[d] - 1e-3, box.max[d] + 1e-3};
        x[k][d] = pick[(k / Dim) % 4];
    }
    return x;
}

// Lattice of spacing dx filling the box, in scrambled order.
template <int Dim>
std::vector<Vec<Dim>> latticeSet(int perAxis, double dx, const DomainBox<Dim>& box) {
    std::vector<Vec<Dim>> x;
    const int total = static_cast<int>(std::pow(perAxis, Dim));
    for (int i = 0; i < total; ++i) {
        Vec<Dim> p;
        int rest = i;
        for (int d = 0; d < Dim; ++d) {
            p[d] = box.min[d] + (rest % perAxis + 0.5) * dx;
            rest /= perAxis;
        }
        x.push_back(p);
    }
    std::mt19937 gen(7);
    std::shuffle(x.begin(), x.end(), gen);
    return x;
}

template <int Dim>
void expectEqualsBruteForce(const std::vector<Vec<Dim>>& x, const Kernel<Dim>& kernel, const DomainBox<Dim>& box,
                            double eta2) {
    NeighbourList<Dim> list;
    list.build(x, kernel, box, eta2);
    const int n = static_cast<int>(x.size());
    ASSERT_EQ(list.particles(), x.size());
    std::size_t totalPairs = 0;
    for (int a = 0; a < n; ++a) {
        std::vector<int> expected;
        for (int b = 0; b < n; ++b)
            if (b != a && box.separation(x[a], x[b]).norm() < kernel.support()) expected.push_back(b);
        totalPairs += expected.size();
        const std::vector<int> found(list.neighbour.begin() + list.offset[a], list.neighbour.begin() + list.offset[a + 1]);
        ASSERT_EQ(found, expected) << "particle " << a;
        for (std::int64_t p = list.offset[a]; p < list.offset[a + 1]; ++p) {
            const int b = list.neighbour[p];
            // Direct evaluation, written out here rather than via DomainBox.
            Vec<Dim> d = x[a] - x[b];
            for (int k = 0; k < Dim; ++k) {
                if (!box.periodic[k]) continue;
                const double length = box.max[k] - box.min[k];
                if (d[k] > 0.5 * length) d[k] -= length;
                if (d[k] < -0.5 * length) d[k] += length;
            }
            const double r = d.norm();
            ASSERT_LT(r, kernel.support());
            EXPECT_NEAR((list.rab[p] - d).norm(), 0.0, 1e-14);
            EXPECT_NEAR(list.r[p], r, 1e-14);
            EXPECT_NEAR(list.W[p], kernel.W(r), 1e-12 * kernel.W0());
            const Vec<Dim> grad = kernel.dWdr(r) / r * d;
            EXPECT_NEAR((list.gradW[p] - grad).norm(), 0.0, 1e-12 * kernel.W0() / kernel.h());
            const double f = d.dot(grad) / (r * r + eta2);
            EXPECT_NEAR(list.F[p], f, 1e-12 * std::abs(kernel.dWdr(kernel.h())) / kernel.h());
            EXPECT_LE(list.F[p], 0.0);
        }
    }
    EXPECT_EQ(list.pairs(), totalPairs);
    EXPECT_GT(totalPairs, 0u);
}

TEST(NeighbourList, RandomOpen2D) {
    const auto box = makeBox<2>(1.0, {false, false});
    expectEqualsBruteForce<2>(randomSet<2>(1500, box, 1), Kernel<2>(KernelType::quintic, 0.02), box, 4e-8);
}

TEST(NeighbourList, RandomOpen3D) {
    const auto box = makeBox<3>(1.0, {false, false, false});
    expectEqualsBruteForce<3>(randomSet<3>(1500, box, 2), Kernel<3>(KernelType::wendlandC2, 0.05), box, 0.0);
}

TEST(NeighbourList, RandomPeriodicOneAxis2D) {
    const auto box = makeBox<2>(1.0, {true, false});
    expectEqualsBruteForce<2>(randomSet<2>(1500, box, 3), Kernel<2>(KernelType::cubic, 0.03), box, 9e-8);
}

TEST(NeighbourList, RandomPeriodicOneAxis3D) {
    const auto box = makeBox<3>(1.0, {false, false, true});
    expectEqualsBruteForce<3>(randomSet<3>(1500, box, 4), Kernel<3>(KernelType::quintic, 0.03), box, 9e-8);
}

TEST(NeighbourList, RandomPeriodicAllAxes2D) {
    const auto box = makeBox<2>(1.0, {true, true});
    expectEqualsBruteForce<2>(randomSet<2>(1500, box, 5), Kernel<2>(KernelType::wendlandC4, 0.04), box, 1e-7);
}

TEST(NeighbourList, RandomPeriodicAllAxes3D) {
    const auto box = makeBox<3>(1.0, {true, true, true});
    expectEqualsBruteForce<3>(randomSet<3>(1500, box, 6), Kernel<3>(KernelType::quintic, 0.04), box, 1e-7);
}

TEST(NeighbourList, LatticeOpenAndPeriodic2D) {
    const double dx = 0.05;
    for (auto periodic : {std::array<bool, 2>{false, false}, std::array<bool, 2>{true, false},
                          std::array<bool, 2>{true, true}}) {
        const auto box = makeBox<2>(30 * dx, periodic);
        // Support 3 dx lands on lattice distances: a pair at exactly the support is excluded.
        expectEqualsBruteForce<2>(latticeSet<2>(30, dx, box), Kernel<2>(KernelType::quintic, dx), box, 1e-4 * dx * dx);
    }
}

TEST(NeighbourList, LatticeOpenAndPeriodic3D) {
    const double dx = 0.1;
    for (auto periodic : {std::array<bool, 3>{false, false, false}, std::array<bool, 3>{false, true, false},
                          std::array<bool, 3>{true, true, true}}) {
        const auto box = makeBox<3>(12 * dx, periodic);
        expectEqualsBruteForce<3>(latticeSet<3>(12, dx, box), Kernel<3>(KernelType::wendlandC2, 1.5 * dx), box, 0.0);
    }
}

TEST(NeighbourList, PeriodicLatticeParticlesAllHaveTheFullSupport) {
    const double dx = 0.1;
    const auto box = makeBox<3>(10 * dx, {true, true, true});
    const Kernel<3> kernel(KernelType::quintic, 1.1 * dx);
    NeighbourList<3> list;
    list.build(latticeSet<3>(10, dx, box), kernel, box, 0.0);
    const std::int64_t first = list.offset[1] - list.offset[0];
    EXPECT_GT(first, 100);
    for (std::size_t a = 0; a < list.particles(); ++a) ASSERT_EQ(list.offset[a + 1] - list.offset[a], first);
}

TEST(NeighbourList, ShortPeriodsOfTwoCellsAndErrorBelowTwoSupports) {
    const auto kernel = Kernel<2>(KernelType::wendlandC2, 0.1);  // support 0.2
    // Period 0.5: two cells per periodic axis, each visited once.
    const auto box = makeBox<2>(0.5, {true, true});
    expectEqualsBruteForce<2>(randomSet<2>(300, box, 8), kernel, box, 0.0);
    const auto tooShort = makeBox<2>(0.39, {true, false});
    NeighbourList<2> list;
    EXPECT_THROW(list.build(randomSet<2>(50, tooShort, 9), kernel, tooShort, 0.0), Error);
}

TEST(NeighbourList, FarOffParticleDoesNotBlowUpTheGrid) {
    const auto box = makeBox<3>(1.0, {false, false, false});
    auto x = randomSet<3>(500, box, 10);
    x.push_back(Vec<3>(1e5, -3e4, 2e5));
    x.push_back(Vec<3>(1e5 + 0.01, -3e4, 2e5));
    const Kernel<3> kernel(KernelType::cubic, 0.05);
    expectEqualsBruteForce<3>(x, kernel, box, 0.0);
    NeighbourList<3> list;
    list.build(x, kernel, box, 0.0);
    EXPECT_LE(list.cellList.numCells(), 2 * x.size() + 64);
}

TEST(NeighbourList, CoincidentParticlesGiveFiniteTerms) {
    std::vector<Vec<2>> x{Vec<2>(0, 0), Vec<2>(0, 0), Vec<2>(0.01, 0)};
    const auto box = makeBox<2>(1.0, {false, false});
    NeighbourList<2> list;
    list.build(x, Kernel<2>(KernelType::quintic, 0.01), box, 0.0);
    ASSERT_EQ(list.pairs(), 6u);
    for (std::size_t p = 0; p < list.pairs(); ++p) {
        EXPECT_TRUE(std::isfinite(list.F[p]));
        EXPECT_TRUE(list.gradW[p].allFinite());
    }
}

TEST(NeighbourList, EmptySet) {
    NeighbourList<3> list;
    list.build({}, Kernel<3>(KernelType::quintic, 0.1), makeBox<3>(1.0, {true, false, false}), 0.0);
    EXPECT_EQ(list.particles(), 0u);
    EXPECT_EQ(list.pairs(), 0u);
}

TEST(NeighbourList, IndependentOfThreadCountAndReusesStorage) {
    const auto box = makeBox<3>(1.0, {true, false, true});
    const auto x = randomSet<3>(4000, box, 11);
    const Kernel<3> kernel(KernelType::quintic, 0.025);
    NeighbourList<3> one, two;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    one.build(x, kernel, box, 1e-6);
    omp_set_num_threads(2);
    two.build(x, kernel, box, 1e-6);
    omp_set_num_threads(saved);
    EXPECT_EQ(one.offset, two.offset);
    EXPECT_EQ(one.neighbour, two.neighbour);
    EXPECT_EQ(one.F, two.F);
    EXPECT_EQ(one.W, two.W);
    for (std::size_t p = 0; p < one.pairs(); ++p) ASSERT_EQ(one.gradW[p], two.gradW[p]);

    const int* before = two.neighbour.data();
    const double* fBefore = two.F.data();
    two.build(x, kernel, box, 1e-6);
    EXPECT_EQ(two.neighbour.data(), before);
    EXPECT_EQ(two.F.data(), fBefore);
    EXPECT_EQ(one.neighbour, two.neighbour);
    EXPECT_GT(two.memoryBytes(), two.pairs() * (sizeof(int) + 3 * sizeof(double)));
}

TEST(CellList, CellOrderIsAPermutationWithEachCellContiguous) {
    const auto box = makeBox<2>(1.0, {true, false});
    const auto x = randomSet<2>(2000, box, 12);
    CellList<2> cells;
    cells.build(x, 0.07, box);
    EXPECT_GE(cells.cellWidth[0], 0.07);
    EXPECT_GE(cells.cellWidth[1], 0.07);
    EXPECT_NEAR(cells.cellWidth[0] * cells.cells[0], 1.0, 1e-12);  // the period divides evenly
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int c = cells.cellOfParticle[i];
        const auto begin = cells.particleInCell.begin() + cells.cellStart[c];
        const auto end = cells.particleInCell.begin() + cells.cellStart[c + 1];
        ASSERT_NE(std::find(begin, end, static_cast<int>(i)), end);
        ASSERT_EQ(cells.linearIndex(cells.cellIndex(x[i])), c);
    }
    const std::vector<Index> order = cells.cellOrder();
    ASSERT_EQ(order.size(), x.size());
    std::vector<Index> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<Index> identity(x.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(sorted, identity);
    // Every cell is one run, by increasing index inside it.
    std::vector<bool> finished(cells.numCells(), false);
    for (std::size_t k = 1; k < order.size(); ++k) {
        const int previous = cells.cellOfParticle[order[k - 1]], current = cells.cellOfParticle[order[k]];
        if (previous == current) {
            ASSERT_LT(order[k - 1], order[k]);
        } else {
            finished[previous] = true;
            ASSERT_FALSE(finished[current]) << "cell " << current << " split";
        }
    }
}

TEST(NeighbourList, ParticlesInCellOrderGiveTheSameLists) {
    const auto box = makeBox<3>(1.0, {true, false, true});
    const auto x = randomSet<3>(3000, box, 13);
    const Kernel<3> kernel(KernelType::wendlandC4, 0.04);
    CellList<3> cells;
    cells.build(x, kernel.support(), box);
    const std::vector<Index> order = cells.cellOrder();
    std::vector<Vec<3>> reordered(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) reordered[i] = x[order[i]];
    expectEqualsBruteForce<3>(reordered, kernel, box, 1e-8);
}

// A Verlet list with a skin: as the particles take small random steps (some across the
// periodic faces), the pairs within the radius are those of brute force at every step, with
// their r_ab, while the search runs far less often than once a step.
template <int Dim>
void expectSkinListFollowsMotion(const DomainBox<Dim>& box, unsigned seed) {
    auto x = randomSet<Dim>(Dim == 2 ? 800 : 600, box, seed);
    const double radius = Dim == 2 ? 0.12 : 0.2, skin = 0.02, stepLength = 0.0007;
    std::mt19937 gen(seed + 100);
    std::normal_distribution<double> normal(0.0, 1.0);
    SkinPairList<Dim> pairs;
    const int steps = 40;
    for (int step = 0; step < steps; ++step) {
        pairs.update(x, radius, skin, box, "the test radius");
        const NeighbourList<Dim>& list = pairs.list();
        const int n = static_cast<int>(x.size());
        for (int a = 0; a < n; ++a) {
            std::vector<int> expected, found;
            for (int b = 0; b < n; ++b)
                if (b != a && box.separation(x[a], x[b]).norm() <= radius) expected.push_back(b);
            for (std::int64_t p = list.offset[a]; p < list.offset[a + 1]; ++p) {
                const int b = list.neighbour[p];
                EXPECT_EQ((list.rab[p] - box.separation(x[a], x[b])).norm(), 0.0);
                EXPECT_EQ(list.r[p], list.rab[p].norm());
                if (list.r[p] <= radius) found.push_back(b);
            }
            ASSERT_EQ(found, expected) << "step " << step << ", particle " << a;
        }
        for (auto& p : x) {
            for (int d = 0; d < Dim; ++d) p[d] += stepLength * normal(gen);
            box.wrap(p);
        }
    }
    EXPECT_GE(pairs.searches(), 2);
    EXPECT_LE(pairs.searches(), steps / 4);
}

TEST(SkinPairList, FollowsRandomMotionOpen2D) { expectSkinListFollowsMotion<2>(makeBox<2>(1.0, {false, false}), 11); }

TEST(SkinPairList, FollowsRandomMotionPeriodic2D) { expectSkinListFollowsMotion<2>(makeBox<2>(1.0, {true, true}), 12); }

TEST(SkinPairList, FollowsRandomMotionPeriodic3D) {
    expectSkinListFollowsMotion<3>(makeBox<3>(1.0, {true, false, true}), 13);
}

TEST(DomainBox, MinimumImageAndWrap) {
    DomainBox<3> box;
    box.min = Vec<3>(0, -1, 2);
    box.max = Vec<3>(1, 1, 5);
    box.periodic = {true, true, false};
    EXPECT_TRUE(box.anyPeriodic());
    const Vec<3> d = box.separation(Vec<3>(0.95, 0.9, 2.1), Vec<3>(0.05, -0.9, 4.9));
    EXPECT_NEAR(d[0], -0.1, 1e-14);
    EXPECT_NEAR(d[1], -0.2, 1e-14);
    EXPECT_NEAR(d[2], -2.8, 1e-14);  // open axis: no image
    // Unwrapped positions several periods away.
    const Vec<3> far = box.separation(Vec<3>(3.05, 0.0, 3.0), Vec<3>(-0.05, 4.1, 3.0));
    EXPECT_NEAR(far[0], 0.1, 1e-12);
    EXPECT_NEAR(far[1], -0.1, 1e-12);

    Vec<3> x(-0.25, 3.5, 7.0);
    box.wrap(x);
    EXPECT_NEAR(x[0], 0.75, 1e-15);
    EXPECT_NEAR(x[1], -0.5, 1e-15);
    EXPECT_EQ(x[2], 7.0);
    Vec<3> edge(1.0, -1e-17, 0.0);
    box.wrap(edge);
    EXPECT_EQ(edge[0], 0.0);
    EXPECT_GE(edge[1], -1.0);
    EXPECT_LT(edge[1], 1.0);
    DomainBox<2> open;
    EXPECT_FALSE(open.anyPeriodic());
}

}  // namespace
}  // namespace spherule
