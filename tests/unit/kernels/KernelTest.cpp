// Kernels of SPEC.md section 1: normalisation, derivative, support, names.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "kernels/Kernel.hpp"

namespace spherule {
namespace {

constexpr std::array<KernelType, 4> allKernels{KernelType::quintic, KernelType::wendlandC2, KernelType::wendlandC4,
                                               KernelType::cubic};

// int_0^R g(r) dr by 16-point Gauss-Legendre on `panels` panels per unit of q; written
// independently of the library's quadrature.
template <class G>
double radialIntegral(double support, int panels, G&& g) {
    // Nodes/weights of 16-point Gauss-Legendre computed by Newton on P_16.
    constexpr int n = 16;
    std::array<double, n> nodes{}, weights{};
    for (int i = 0; i < n; ++i) {
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            const double dp = n * (x * p1 - p0) / (x * x - 1);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) {
                weights[i] = 2 / ((1 - x * x) * dp * dp);
                break;
            }
        }
        nodes[i] = x;
    }
    double sum = 0;
    const double width = support / panels;
    for (int p = 0; p < panels; ++p)
        for (int i = 0; i < n; ++i) sum += 0.5 * width * weights[i] * g(width * (p + 0.5 * (nodes[i] + 1)));
    return sum;
}

template <int Dim>
double normalisation(const Kernel<Dim>& kernel) {
    const double pi = std::numbers::pi;
    // Panels aligned with the breakpoints at integer q: 4 per unit of q.
    const int panels = 4 * static_cast<int>(std::lround(kernel.supportFactor()));
    return radialIntegral(kernel.support(), panels, [&](double r) {
        return Dim == 2 ? 2 * pi * r * kernel.W(r) : 4 * pi * r * r * kernel.W(r);
    });
}

TEST(Kernel, NormalisedIn2DAnd3DForEveryKernel) {
    for (KernelType type : allKernels) {
        for (double h : {1.0, 0.013, 2.7}) {
            EXPECT_NEAR(normalisation(Kernel<2>(type, h)), 1.0, 1e-10) << kernelName(type) << " 2D h=" << h;
            EXPECT_NEAR(normalisation(Kernel<3>(type, h)), 1.0, 1e-10) << kernelName(type) << " 3D h=" << h;
        }
    }
}

TEST(Kernel, SupportRadius) {
    EXPECT_DOUBLE_EQ(Kernel<2>(KernelType::quintic, 0.5).support(), 1.5);
    EXPECT_DOUBLE_EQ(Kernel<3>(KernelType::wendlandC2, 0.5).support(), 1.0);
    EXPECT_DOUBLE_EQ(Kernel<3>(KernelType::wendlandC4, 0.5).support(), 1.0);
    EXPECT_DOUBLE_EQ(Kernel<2>(KernelType::cubic, 0.5).support(), 1.0);
    for (KernelType type : allKernels) {
        const Kernel<3> kernel(type, 0.7);
        EXPECT_EQ(kernel.W(kernel.support()), 0.0) << kernelName(type);
        EXPECT_EQ(kernel.W(1.5 * kernel.support()), 0.0) << kernelName(type);
        EXPECT_EQ(kernel.dWdr(1.5 * kernel.support()), 0.0) << kernelName(type);
        EXPECT_GT(kernel.W(0.999 * kernel.support()), 0.0) << kernelName(type);
    }
}

TEST(Kernel, ValuesAtOrigin) {
    const double pi = std::numbers::pi;
    // f(0): quintic 3^5 - 6 2^5 + 15 = 66; the others 1.
    EXPECT_NEAR(Kernel<2>(KernelType::quintic, 1.0).W0(), 66 * 7 / (478 * pi), 1e-15);
    EXPECT_NEAR(Kernel<3>(KernelType::quintic, 2.0).W0(), 66 / (120 * pi) / 8, 1e-15);
    EXPECT_NEAR(Kernel<2>(KernelType::wendlandC2, 1.0).W0(), 7 / (4 * pi), 1e-15);
    EXPECT_NEAR(Kernel<3>(KernelType::wendlandC4, 1.0).W0(), 495 / (256 * pi), 1e-15);
    EXPECT_NEAR(Kernel<3>(KernelType::cubic, 1.0).W0(), 1 / pi, 1e-15);
}

TEST(Kernel, DerivativeMatchesFiniteDifferenceAndIsNonPositive) {
    for (KernelType type : allKernels) {
        const Kernel<2> kernel(type, 1.3);
        EXPECT_EQ(kernel.dWdr(0.0), 0.0) << kernelName(type);
        const double step = 1e-6;
        for (double q = 0.05; q < kernel.supportFactor(); q += 0.0731) {
            const double r = q * kernel.h();
            const double fd = (kernel.W(r + step) - kernel.W(r - step)) / (2 * step);
            EXPECT_NEAR(kernel.dWdr(r), fd, 1e-7 * (1 + std::abs(fd))) << kernelName(type) << " q=" << q;
            EXPECT_LE(kernel.dWdr(r), 0.0) << kernelName(type) << " q=" << q;
        }
    }
}

TEST(Kernel, ContinuousAcrossBreakpoints) {
    for (KernelType type : allKernels) {
        const Kernel<3> kernel(type, 1.0);
        for (double q = 1; q < kernel.supportFactor(); q += 1) {
            EXPECT_NEAR(kernel.W(q - 1e-12), kernel.W(q + 1e-12), 1e-10) << kernelName(type);
            EXPECT_NEAR(kernel.dWdr(q - 1e-12), kernel.dWdr(q + 1e-12), 1e-10) << kernelName(type);
        }
    }
}

TEST(Kernel, NamesRoundTrip) {
    ASSERT_EQ(kernelNames().size(), 4u);
    for (const std::string& name : kernelNames()) EXPECT_EQ(kernelName(kernelTypeFromName(name)), name);
    EXPECT_EQ(kernelTypeFromName("wendlandC2"), KernelType::wendlandC2);
    EXPECT_THROW(kernelTypeFromName("gaussian"), std::invalid_argument);
    EXPECT_THROW(kernelTypeFromName("Quintic"), std::invalid_argument);
    EXPECT_THROW(Kernel<2>(KernelType::quintic, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace spherule
