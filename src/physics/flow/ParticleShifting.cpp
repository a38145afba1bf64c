#include "physics/flow/ParticleShifting.hpp"

namespace spherule {

template <int Dim>
const std::vector<Vec<Dim>>& ParticleShifting<Dim>::compute(const Simulation<Dim>& sim, double maxSpeed, double dt)
{
    const auto& nl = sim.neighbours;
    const auto& V = sim.volume;
    const auto& gate = sim.freeSurface.gate();
    const std::size_t n = sim.particles.size();
    const double h = sim.kernel.h();
    const double maxShift = 0.1 * h;
    // Lind et al.'s anti-clumping weight 1 + 0.2 (W_ab / W(dx))^4 repels pairs closer than dx.
    const double inverseWdx = 1.0 / sim.kernel.W(sim.dx);
    shift_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        Vec<Dim> gradC = Vec<Dim>::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const double ratio = nl.W[q] * inverseWdx;
            const double ratio2 = ratio * ratio;
            gradC += V[nl.neighbour[q]] * (1.0 + 0.2 * ratio2 * ratio2) * nl.gradW[q];
        }
        Vec<Dim> shift = -2.0 * h * maxSpeed * dt * gradC;
        if (gate[a] > 0) {
            const double norm = gradC.norm();
            if (norm > 0) {
                const Vec<Dim> normal = gradC / norm;
                shift -= shift.dot(normal) * normal;
            }
        }
        const double length = shift.norm();
        if (length > maxShift) shift *= maxShift / length;
        shift_[a] = shift;
    }
    return shift_;
}

template class ParticleShifting<2>;
template class ParticleShifting<3>;

}  // namespace spherule
