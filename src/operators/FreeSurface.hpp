#pragma once
// Free-surface detection by kernel deficiency with the narrow-band gate (SPEC.md section 3).
// The missing part of a truncated support is treated as filled with imaginary particles at
// the ambient value; its size is the difference between the perfect-lattice full-support
// sum K_ref and the particle's own sum, so no ghost particles are made.
#include <vector>

#include "core/Types.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourList.hpp"

namespace spherule {

struct FreeSurfaceSettings {
    double shepardThreshold = 0.9;  // Shepard sum below this: a surface particle
    double bandWidth = 0;           // gate also particles within this distance of one (m)
};

template <int Dim>
class FreeSurface {
public:
    // K_ref = sum_{b != a} dx^d F_ab on a synthetic perfect lattice with the case's kernel,
    // h/dx and eta (never the continuous integral: SPEC.md section 3).
    FreeSurface(const Kernel<Dim>& kernel, double dx, double eta2, FreeSurfaceSettings settings);

    // Recomputes Shepard sums, F-sums, deficiencies and the gate from the neighbour list.
    // volume[a] = m_a / rho_a.
    void update(const NeighbourList<Dim>& neighbours, const std::vector<double>& volume);

    double referenceSumF() const { return kRef_; }  // K_ref (< 0)
    const std::vector<double>& shepard() const { return shepard_; }  // sum_b V_b W_ab incl. self
    const std::vector<double>& sumVF() const { return sumVF_; }      // sum_{b != a} V_b F_ab
    // Missing support max(0, sum V F - K_ref) >= 0, times the gate: what the Dirichlet
    // terms of paper eq. 10 and 13 multiply (SPEC.md section 3).
    const std::vector<double>& gatedDeficiency() const { return gatedDeficiency_; }
    // Ungated deficiency as a fraction of |K_ref| (output field `deficiency`).
    const std::vector<double>& deficiencyFraction() const { return deficiencyFraction_; }
    const std::vector<double>& gate() const { return gate_; }  // g_a: 0 or 1 (output `freeSurface`)
    std::size_t gatedCount() const { return gatedCount_; }
    const FreeSurfaceSettings& settings() const { return settings_; }

private:
    FreeSurfaceSettings settings_;
    double w0_;
    double kRef_;
    std::vector<double> shepard_, sumVF_, gatedDeficiency_, deficiencyFraction_, gate_;
    std::vector<char> surface_;
    std::size_t gatedCount_ = 0;
};

extern template class FreeSurface<2>;
extern template class FreeSurface<3>;

}  // namespace spherule
