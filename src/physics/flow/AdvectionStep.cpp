#include "physics/flow/AdvectionStep.hpp"

#include "core/Format.hpp"
#include "particles/FieldNames.hpp"
#include "physics/flow/SolidMotionStep.hpp"

namespace spherule {

template <int Dim>
AdvectionStep<Dim>::AdvectionStep(const Simulation<Dim>& sim, const FlowSettings& settings,
                                  std::shared_ptr<FlowGuard<Dim>> guard)
    : advection_(settings.advection), shifting_(settings.shifting), guard_(std::move(guard))
{
}

template <int Dim>
void AdvectionStep<Dim>::registerFields(Simulation<Dim>& sim)
{
    velocity_ = sim.particles.addVector(fieldName::velocity);
    startVelocity_ = sim.particles.addVector(fieldName::startVelocity, false);
    motion_ = sim.particles.addInt(fieldName::motion, 0, false);
}

template <int Dim>
void AdvectionStep<Dim>::advect(Simulation<Dim>& sim, double dt)
{
    Stopwatch watch;
    auto& x = sim.particles.positions();
    const auto& U = sim.particles[velocity_];
    const auto& U0 = sim.particles[startVelocity_];
    const auto& motion = sim.particles[motion_];
    const std::vector<Vec<Dim>>* shift = shifting_ ? &shifter_.compute(sim, guard_->maxSpeed(), dt) : nullptr;
    constexpr auto freeMotion = static_cast<std::int64_t>(Motion::free);
    for (std::size_t a = 0; a < x.size(); ++a) {
        if (motion[a] != freeMotion) continue;
        if (shift) x[a] += (*shift)[a];
        // SPEC.md section 5, step 5. The trapezoidal rule moves with a velocity the projection
        // never made divergence-free, which grows a rigid rotation's angular momentum by
        // dt Omega^2 / 2 per unit time (F3); the default moves with u^{n+1}.
        if (advection_ == Advection::implicit)
            x[a] += dt * U[a];
        else
            x[a] += 0.5 * dt * (U0[a] + U[a]);
        sim.domain.wrap(x[a]);
    }
    guard_->checkEscaped(sim, dt);
    seconds_ += watch.seconds();
}

template <int Dim>
std::string AdvectionStep<Dim>::timingSummary() const
{
    return "  advection: advection " + formatNumber(seconds_, 4) + " s\n";
}

template <int Dim>
void AdvectionStep<Dim>::describe(Log& log) const
{
    log.stream() << "    advection          " << advectionName(advection_)
                 << (advection_ == Advection::implicit ? " r += dt u^{n+1}\n" : " r += dt (u^n + u^{n+1})/2\n");
}

template class AdvectionStep<2>;
template class AdvectionStep<3>;

}  // namespace spherule
