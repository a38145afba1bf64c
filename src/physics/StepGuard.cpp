#include "physics/StepGuard.hpp"

#include "core/Format.hpp"

namespace spherule {

namespace {
// What each module adds about its state (PhysicsModule::failureDiagnosis), "; "-separated.
template <int Dim>
std::string diagnoses(const Simulation<Dim>& sim, const typename StepGuard<Dim>::Modules& modules)
{
    std::string out;
    for (const auto& m : modules) {
        const std::string d = m->failureDiagnosis(sim);
        if (!d.empty()) out += "; " + d;
    }
    return out;
}
}  // namespace

template <int Dim>
void StepGuard<Dim>::checkLimit(const Simulation<Dim>& sim, const TimeStepLimit& limit, const Modules& modules) const
{
    if (!(referenceDeltaT_ > 0) || !(limit.value < collapsedStepFraction * referenceDeltaT_)) return;
    throw NumericalFailure("the time step collapsed: the " + limit.name + " limit is " + formatNumber(limit.value) +
                           " s, below " + formatNumber(collapsedStepFraction) + " of the reference step " +
                           formatNumber(referenceDeltaT_) + " s (maxDeltaT, or deltaT) of system/controlDict" +
                           diagnoses(sim, modules));
}

template <int Dim>
void StepGuard<Dim>::checkFinite(const Simulation<Dim>& sim, double time, double dt, const Modules& modules) const
{
    const auto found = sim.particles.findNonFinite();
    if (!found) return;
    throw NumericalFailure("blow-up: " + found->field + " of particle " +
                           std::to_string(sim.particles.ids()[found->particle]) + " is not finite (" +
                           std::to_string(found->particles) + " particle" + (found->particles == 1 ? "" : "s") +
                           ") after the step from time " + formatNumber(time) + " s with dt " + formatNumber(dt) +
                           " s" + diagnoses(sim, modules));
}

template class StepGuard<2>;
template class StepGuard<3>;

}  // namespace spherule
