#pragma once
// Fickian particle shifting, flow { shifting on; } (Lind et al. 2012, with the velocity scaling
// of Skillen et al. 2013; SPEC.md section 5): delta r_a = -D grad C_a, C_a = sum_b V_b W_ab,
// D = 2 h |u|max dt, so delta r vanishes with dt and D is ~0.5 h^2 at the CFL limit. The global
// |u|max, not |u_a|: the lattice degenerates first at the stagnation points, where u_a = 0.
// On gated free-surface particles grad C is mostly the truncation of the support: only the
// part tangential to the surface (normal -grad C / |grad C|) is kept. Capped at 0.1 h.
// A strategy of AdvectionStep, which adds the shift ahead of r += dt u.
#include <vector>

#include "physics/Simulation.hpp"

namespace spherule {

template <int Dim>
class ParticleShifting {
public:
    // The shift of every particle on the current neighbour list; maxSpeed = |u^{n+1}|max.
    const std::vector<Vec<Dim>>& compute(const Simulation<Dim>& sim, double maxSpeed, double dt);

private:
    std::vector<Vec<Dim>> shift_;
};

extern template class ParticleShifting<2>;
extern template class ParticleShifting<3>;

}  // namespace spherule
