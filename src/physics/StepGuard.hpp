#pragma once
// The run's guard over every module (SPEC.md section 9, ARCHITECTURE.md "Errors and output
// safety"): after each step every real field of the particle state (whichever module owns it)
// is finite, and before it the binding time-step limit of all modules stays above a floor.
// Either failure is a NumericalFailure, so the solver writes the failure snapshot and keeps
// the good time directories. The flow modules' own FlowGuard fires first where it applies,
// with the flow's diagnosis; this guard covers heat, phase change, surface tension and any
// module added later.
#include <memory>
#include <vector>

#include "physics/PhysicsModule.hpp"

namespace spherule {

// A binding limit below this fraction of the reference dt is a collapsed step: the run could
// not reach endTime (a blow-up on its way, or a property far off its scale).
inline constexpr double collapsedStepFraction = 1e-12;

template <int Dim>
class StepGuard {
public:
    using Modules = std::vector<std::unique_ptr<PhysicsModule<Dim>>>;

    // referenceDeltaT: collapseReferenceDeltaT of the controlDict (io/TimeControls.hpp).
    explicit StepGuard(double referenceDeltaT) : referenceDeltaT_(referenceDeltaT) {}

    // Throws when `limit` (the min over the modules) fell below collapsedStepFraction of the reference dt.
    void checkLimit(const Simulation<Dim>& sim, const TimeStepLimit& limit, const Modules& modules) const;
    // Throws naming the first non-finite field value the step from `time` with `dt` left.
    void checkFinite(const Simulation<Dim>& sim, double time, double dt, const Modules& modules) const;

private:
    double referenceDeltaT_ = 0;
};

extern template class StepGuard<2>;
extern template class StepGuard<3>;

}  // namespace spherule
