#pragma once
// A square lattice of spacing dx on [0, 1)^2 (optionally perturbed by up to `jitter` dx per
// axis), its neighbour list with the Wendland C2 kernel at h = 1.3 dx, rho = 1000 and m = rho dx^2.
#include <cmath>
#include <random>
#include <vector>

#include "neighbours/NeighbourList.hpp"
#include "operators/KernelGradient.hpp"

namespace spherule::test {

struct OperatorLattice {
    static constexpr int perAxis = 20;
    double dx = 1.0 / perAxis;
    Kernel<2> kernel{KernelType::wendlandC2, 1.3 * dx};
    DomainBox<2> domain;
    std::vector<Vec<2>> x;
    std::vector<double> mass, density, volume;
    NeighbourList<2> neighbours;

    explicit OperatorLattice(double jitter, unsigned seed = 3)
    {
        domain.max = Vec<2>::Ones();
        std::mt19937 gen(seed);
        std::uniform_real_distribution<double> offset(-jitter, jitter);
        for (int i = 0; i < perAxis; ++i)
            for (int j = 0; j < perAxis; ++j)
                x.emplace_back((i + 0.5 + offset(gen)) * dx, (j + 0.5 + offset(gen)) * dx);
        density.assign(x.size(), 1000.0);
        mass.assign(x.size(), 1000.0 * dx * dx);
        volume.assign(x.size(), dx * dx);
        neighbours.build(x, kernel, domain, 0.01 * kernel.h() * kernel.h());
    }

    // Whole support inside the lattice (its boundary more than the support radius away).
    bool interior(std::size_t a) const
    {
        const double margin = kernel.support() + dx;
        return x[a].minCoeff() > margin && x[a].maxCoeff() < 1.0 - margin;
    }

    SphOperands<2> operands(const KernelGradient<2>& gradient) const { return {neighbours, mass, density, gradient}; }
};

}  // namespace spherule::test
