// Lattice reference sums (SPEC.md sections 1 and 3) and the values of VALIDATION.md "Unit level".
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

#include "kernels/LatticeSums.hpp"

namespace spherule {
namespace {

using Point = std::array<double, 3>;

// Direct lattice sums about particle a = (ia, ja, ka) dx of an (unbounded) lattice whose origin is
// shifted by `shift`, independent of the library: sum over b != a of visit(x_a, x_b, r_ab).
template <int Dim>
void forEachNeighbour(const Kernel<Dim>& kernel, double dx, const Point& xa,
                      const std::function<void(const Point& xb, const Point& rab, double r)>& visit) {
    const int n = static_cast<int>(kernel.support() / dx) + 2;
    const int nz = Dim == 3 ? n : 0;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -nz; k <= nz; ++k) {
                if (i == 0 && j == 0 && k == 0) continue;
                const Point rab{-i * dx, -j * dx, -k * dx};
                const Point xb{xa[0] - rab[0], xa[1] - rab[1], xa[2] - rab[2]};
                const double r = std::sqrt(rab[0] * rab[0] + rab[1] * rab[1] + rab[2] * rab[2]);
                if (r < kernel.support()) visit(xb, rab, r);
            }
}

template <int Dim>
double gradientSumNorm(KernelType type, double hOverDx) {
    const double dx = 0.01;
    const Kernel<Dim> kernel(type, hOverDx * dx);
    const Point xa{0.37 + 12 * dx, -0.71 + 5 * dx, Dim == 3 ? 0.13 : 0.0};
    const double volume = std::pow(dx, Dim);
    Point sum{0, 0, 0};
    forEachNeighbour<Dim>(kernel, dx, xa, [&](const Point&, const Point& rab, double r) {
        for (int d = 0; d < 3; ++d) sum[d] += volume * kernel.dWdr(r) * rab[d] / r;
    });
    return std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]) * kernel.h();
}

TEST(LatticeSums, GradientSumVanishesOnInteriorLatticeParticle) {
    for (KernelType type : {KernelType::quintic, KernelType::wendlandC2, KernelType::wendlandC4, KernelType::cubic}) {
        for (double hOverDx : {1.0, 1.3, 1.5, 2.0}) {
            EXPECT_LT(gradientSumNorm<2>(type, hOverDx), 1e-10) << kernelName(type) << " h/dx=" << hOverDx;
            EXPECT_LT(gradientSumNorm<3>(type, hOverDx), 1e-10) << kernelName(type) << " h/dx=" << hOverDx;
        }
    }
}

TEST(LatticeSums, ShepardQuinticWithin2e4OfOne) {
    for (double hOverDx : {1.0, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3}) {
        const double dx = 0.02;
        EXPECT_NEAR(LatticeSums<2>::shepard(Kernel<2>(KernelType::quintic, hOverDx * dx), dx), 1.0, 2e-4)
            << "h/dx=" << hOverDx;
        EXPECT_NEAR(LatticeSums<3>::shepard(Kernel<3>(KernelType::quintic, hOverDx * dx), dx), 1.0, 2e-4)
            << "h/dx=" << hOverDx;
    }
}

TEST(LatticeSums, ShepardOtherKernels) {
    const double dx = 0.5;
    EXPECT_NEAR(LatticeSums<2>::shepard(Kernel<2>(KernelType::wendlandC2, 1.5 * dx), dx), 1.0051, 5e-5);
    EXPECT_NEAR(LatticeSums<3>::shepard(Kernel<3>(KernelType::wendlandC2, 1.5 * dx), dx), 1.0031, 5e-5);
    EXPECT_NEAR(LatticeSums<3>::shepard(Kernel<3>(KernelType::cubic, 1.3 * dx), dx), 0.9973, 5e-5);
}

TEST(LatticeSums, ShepardIsSumWPlusSelf) {
    const double dx = 0.1;
    const Kernel<3> kernel(KernelType::wendlandC4, 1.7 * dx);
    double direct = 0;
    forEachNeighbour<3>(kernel, dx, {0, 0, 0}, [&](const Point&, const Point&, double r) { direct += kernel.W(r); });
    direct *= dx * dx * dx;
    EXPECT_NEAR(LatticeSums<3>::sumW(kernel, dx), direct, 1e-14);
    EXPECT_NEAR(LatticeSums<3>::shepard(kernel, dx), direct + dx * dx * dx * kernel.W0(), 1e-14);
}

struct FullSupportCase {
    KernelType type;
    double hOverDx;
    double fraction2D;
    double fraction3D;
};

TEST(LatticeSums, FullSupportSumOfFAsFractionOfContinuousIntegral) {
    const std::array<FullSupportCase, 4> cases{{{KernelType::quintic, 1.0, 0.7127, 0.8423},
                                                {KernelType::wendlandC2, 1.5, 0.7275, 0.8706},
                                                {KernelType::wendlandC2, 2.0, 0.8352, 0.9402},
                                                {KernelType::cubic, 1.3, 0.7591, 0.8730}}};
    const double dx = 0.003;
    for (const FullSupportCase& c : cases) {
        const Kernel<2> k2(c.type, c.hOverDx * dx);
        const Kernel<3> k3(c.type, c.hOverDx * dx);
        EXPECT_NEAR(LatticeSums<2>::sumF(k2, dx, 0.0) / LatticeSums<2>::continuousIntegralF(k2), c.fraction2D, 5e-5)
            << kernelName(c.type) << " h/dx=" << c.hOverDx;
        EXPECT_NEAR(LatticeSums<3>::sumF(k3, dx, 0.0) / LatticeSums<3>::continuousIntegralF(k3), c.fraction3D, 5e-5)
            << kernelName(c.type) << " h/dx=" << c.hOverDx;
    }
}

TEST(LatticeSums, SumFMatchesDirectSumAndScalesAsOneOverDxSquared) {
    const double dx = 0.01;
    const double eta2 = 1e-4 * dx * dx;
    const Kernel<2> kernel(KernelType::quintic, 1.1 * dx);
    double direct = 0;
    forEachNeighbour<2>(kernel, dx, {0, 0, 0}, [&](const Point&, const Point&, double r) {
        direct += dx * dx * r * kernel.dWdr(r) / (r * r + eta2);
    });
    const double sum = LatticeSums<2>::sumF(kernel, dx, eta2);
    EXPECT_NEAR(sum, direct, 1e-12 * std::abs(direct));
    EXPECT_LT(sum, 0.0);
    // Scale invariance: dx^2 sum F depends only on h/dx and eta/h.
    const double dx2 = 0.37;
    const double sum2 = LatticeSums<2>::sumF(Kernel<2>(KernelType::quintic, 1.1 * dx2), dx2, 1e-4 * dx2 * dx2);
    EXPECT_NEAR(sum * dx * dx, sum2 * dx2 * dx2, 1e-12);
    EXPECT_NEAR(LatticeSums<2>::kappaRef(kernel, dx, eta2, 1000.0), 2.0 / 1000.0 * sum, 1e-15 * std::abs(sum));
}

TEST(LatticeSums, ContinuousIntegralOfF) {
    const double pi = 3.14159265358979323846;
    const Kernel<2> k2(KernelType::wendlandC2, 0.2);
    EXPECT_NEAR(LatticeSums<2>::continuousIntegralF(k2), -2 * pi * k2.W0(), 1e-12);
    // 3D Wendland C2: int_0^2h W dr = sigma/h^2 int_0^2 (1-q/2)^4 (2q+1) dq = sigma/h^2 * 4/3... computed
    // symbolically: int_0^2 (1-q/2)^4 (2q+1) dq = 2 (int_0^1 t^4 (5 - 4t) dt) = 2 (1 - 2/3) = 2/3.
    const double h = 0.2;
    const Kernel<3> k3(KernelType::wendlandC2, h);
    EXPECT_NEAR(LatticeSums<3>::continuousIntegralF(k3), -4 * pi * 21 / (16 * pi) / (h * h) * 2.0 / 3.0, 1e-10);
}

// Brookshaw Laplacian lap(f)_a = 2 sum_b V (f_a - f_b) F_ab (SPEC.md section 2) at an interior
// lattice particle away from the origin.
template <int Dim>
double latticeLaplacian(const Kernel<Dim>& kernel, double dx, double eta2, const std::function<double(const Point&)>& f) {
    const Point xa{3 * dx, -2 * dx, Dim == 3 ? 5 * dx : 0.0};
    const double volume = std::pow(dx, Dim);
    double lap = 0;
    forEachNeighbour<Dim>(kernel, dx, xa, [&](const Point& xb, const Point&, double r) {
        lap += 2 * volume * (f(xa) - f(xb)) * r * kernel.dWdr(r) / (r * r + eta2);
    });
    return lap;
}

struct MomentCase {
    int dim;
    KernelType type;
    double hOverDx;
    double factor;
};

TEST(LatticeSums, LaplacianOfQuadraticsAndSecondMomentFactor) {
    const std::array<MomentCase, 3> cases{{{2, KernelType::quintic, 1.3, 1.00061},
                                           {2, KernelType::cubic, 1.3, 1.01054},
                                           {3, KernelType::cubic, 1.3, 0.99348}}};
    const auto xx = [](const Point& p) { return p[0] * p[0]; };
    const auto xy = [](const Point& p) { return p[0] * p[1]; };
    const double dx = 0.02;
    for (const MomentCase& c : cases) {
        double factor = 0, lapXX = 0, lapXY = 0;
        if (c.dim == 2) {
            const Kernel<2> kernel(c.type, c.hOverDx * dx);
            factor = LatticeSums<2>::laplacianSecondMomentFactor(kernel, dx, 0.0);
            lapXX = latticeLaplacian<2>(kernel, dx, 0.0, xx);
            lapXY = latticeLaplacian<2>(kernel, dx, 0.0, xy);
        } else {
            const Kernel<3> kernel(c.type, c.hOverDx * dx);
            factor = LatticeSums<3>::laplacianSecondMomentFactor(kernel, dx, 0.0);
            lapXX = latticeLaplacian<3>(kernel, dx, 0.0, xx);
            lapXY = latticeLaplacian<3>(kernel, dx, 0.0, xy);
        }
        EXPECT_NEAR(factor, c.factor, 5e-6) << kernelName(c.type) << " " << c.dim << "D";
        EXPECT_NEAR(lapXX, 2 * factor, 1e-9) << kernelName(c.type) << " " << c.dim << "D";
        EXPECT_NEAR(lapXY, 0.0, 1e-9) << kernelName(c.type) << " " << c.dim << "D";
    }
}

TEST(LatticeSums, SecondMomentFactorWithMorrisEta) {
    const double dx = 0.05;
    const double h = dx;
    const Kernel<2> kernel(KernelType::quintic, h);
    EXPECT_NEAR(LatticeSums<2>::laplacianSecondMomentFactor(kernel, dx, 0.01 * h * h), 0.99396, 5e-6);
    // The default eta^2 = 1e-4 h^2 (SPEC.md section 0) costs 100 times less.
    const double exact = LatticeSums<2>::laplacianSecondMomentFactor(kernel, dx, 0.0);
    const double small = LatticeSums<2>::laplacianSecondMomentFactor(kernel, dx, 1e-4 * h * h);
    const double morris = LatticeSums<2>::laplacianSecondMomentFactor(kernel, dx, 0.01 * h * h);
    EXPECT_NEAR((exact - small) / (exact - morris), 0.01, 1e-3);
}

}  // namespace
}  // namespace spherule
