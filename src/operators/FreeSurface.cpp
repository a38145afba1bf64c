#include "operators/FreeSurface.hpp"

#include <algorithm>

#include "kernels/LatticeSums.hpp"

namespace spherule {

template <int Dim>
FreeSurface<Dim>::FreeSurface(const Kernel<Dim>& kernel, double dx, double eta2, FreeSurfaceSettings settings)
    : settings_(settings), w0_(kernel.W0()), kRef_(LatticeSums<Dim>::sumF(kernel, dx, eta2))
{
}

template <int Dim>
void FreeSurface<Dim>::update(const NeighbourList<Dim>& nl, const std::vector<double>& volume)
{
    const std::size_t n = nl.particles();
    shepard_.resize(n);
    sumVF_.resize(n);
    gatedDeficiency_.resize(n);
    deficiencyFraction_.resize(n);
    gate_.resize(n);
    surface_.resize(n);

    const double threshold = settings_.shepardThreshold;
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        double shepard = volume[a] * w0_;
        double sumF = 0;
        for (auto k = nl.offset[a]; k < nl.offset[a + 1]; ++k) {
            const double vb = volume[nl.neighbour[k]];
            shepard += vb * nl.W[k];
            sumF += vb * nl.F[k];
        }
        shepard_[a] = shepard;
        sumVF_[a] = sumF;
        deficiencyFraction_[a] = std::max(0.0, sumF - kRef_) / -kRef_;
        surface_[a] = shepard < threshold;
    }

    // The gate: surface particles and every particle within the band of one (SPEC.md 3).
    const double band = settings_.bandWidth;
    std::size_t gated = 0;
#pragma omp parallel for schedule(static) reduction(+ : gated)
    for (std::size_t a = 0; a < n; ++a) {
        bool g = surface_[a];
        for (auto k = nl.offset[a]; !g && k < nl.offset[a + 1]; ++k)
            g = surface_[nl.neighbour[k]] && nl.r[k] <= band;
        gate_[a] = g ? 1.0 : 0.0;
        gatedDeficiency_[a] = g ? std::max(0.0, sumVF_[a] - kRef_) : 0.0;
        gated += g;
    }
    gatedCount_ = gated;
}

template class FreeSurface<2>;
template class FreeSurface<3>;

}  // namespace spherule
