#include "kernels/LatticeSums.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace spherule {

namespace {

// Calls visit(offset, r) for every lattice point b != a (a at the origin) with r < support.
template <int Dim, class Visit>
void forEachLatticeNeighbour(const Kernel<Dim>& kernel, double dx, Visit&& visit) {
    if (!(dx > 0)) throw std::invalid_argument("lattice spacing dx must be positive");
    const double support = kernel.support();
    const int n = static_cast<int>(std::ceil(support / dx));
    std::array<int, Dim> i{};
    for (int& c : i) c = -n;
    while (true) {
        double r2 = 0;
        std::array<double, Dim> offset{};
        bool self = true;
        for (int d = 0; d < Dim; ++d) {
            offset[d] = i[d] * dx;
            r2 += offset[d] * offset[d];
            self = self && i[d] == 0;
        }
        const double r = std::sqrt(r2);
        if (!self && r < support) visit(offset, r);
        int d = 0;
        while (d < Dim && ++i[d] > n) i[d++] = -n;
        if (d == Dim) break;
    }
}

// Gauss-Legendre, 8 points on [-1, 1]: exact for the piecewise polynomials of the kernels
// (degree <= 8 between breakpoints at integer q).
constexpr std::array<double, 8> gaussNodes{-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                           -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                           0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> gaussWeights{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                             0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                             0.2223810344533745, 0.1012285362903763};

}  // namespace

template <int Dim>
double LatticeSums<Dim>::sumF(const Kernel<Dim>& kernel, double dx, double eta2) {
    const double volume = std::pow(dx, Dim);
    double sum = 0;
    // r_ab . grad_a W_ab = r dW/dr (SPEC.md section 0).
    forEachLatticeNeighbour<Dim>(kernel, dx, [&](const auto&, double r) {
        sum += volume * r * kernel.dWdr(r) / (r * r + eta2);
    });
    return sum;
}

template <int Dim>
double LatticeSums<Dim>::kappaRef(const Kernel<Dim>& kernel, double dx, double eta2, double rho) {
    return 2.0 / rho * sumF(kernel, dx, eta2);
}

template <int Dim>
double LatticeSums<Dim>::sumW(const Kernel<Dim>& kernel, double dx) {
    const double volume = std::pow(dx, Dim);
    double sum = 0;
    forEachLatticeNeighbour<Dim>(kernel, dx, [&](const auto&, double r) { sum += volume * kernel.W(r); });
    return sum;
}

template <int Dim>
double LatticeSums<Dim>::shepard(const Kernel<Dim>& kernel, double dx) {
    return sumW(kernel, dx) + std::pow(dx, Dim) * kernel.W0();
}

template <int Dim>
double LatticeSums<Dim>::laplacianSecondMomentFactor(const Kernel<Dim>& kernel, double dx, double eta2) {
    const double volume = std::pow(dx, Dim);
    double sum = 0;
    forEachLatticeNeighbour<Dim>(kernel, dx, [&](const auto& offset, double r) {
        sum -= volume * offset[0] * offset[0] * r * kernel.dWdr(r) / (r * r + eta2);
    });
    return sum;
}

template <int Dim>
double LatticeSums<Dim>::continuousIntegralF(const Kernel<Dim>& kernel) {
    constexpr double pi = std::numbers::pi;
    if constexpr (Dim == 2) {
        return -2 * pi * kernel.W0();
    } else {
        // int_0^R W dr, one Gauss-Legendre panel per unit of q (exact for these kernels).
        const double h = kernel.h();
        const int panels = static_cast<int>(std::lround(kernel.supportFactor()));
        double integral = 0;
        for (int p = 0; p < panels; ++p) {
            for (std::size_t g = 0; g < gaussNodes.size(); ++g) {
                const double r = h * (p + 0.5 * (gaussNodes[g] + 1));
                integral += 0.5 * h * gaussWeights[g] * kernel.W(r);
            }
        }
        return -4 * pi * integral;
    }
}

template struct LatticeSums<2>;
template struct LatticeSums<3>;

}  // namespace spherule
