#pragma once
// The latent-heat strategy of heat conduction (SPEC.md section 4): how the capacity C, the
// temperature update and the phase follow the melting band. The heat-conduction module owns
// one and calls it at fixed points of its own step, so no module depends on another's
// place in the module list:
//   initialise  C and the state fields of the initial state, before the operator is built;
//   preStep     capacity(): C of this step, before heat conduction refreshes rho C;
//   heat        updateTemperature(): T^{n+1} (the conduction step on C unless the model
//               updates T itself, as the enthalpy model does);
//   phase       phase(): the phase flip and the state fields, after flow's advect.
// SensibleHeat (no phase change) is the default; `phaseChange on;` selects EffectiveCapacity
// (paper eq. 14-15) or Enthalpy (createLatentHeatModel, physics/phaseChange/PhaseChange.hpp).
#include <string>

#include "physics/Simulation.hpp"

namespace spherule {

template <int Dim>
class HeatConduction;

template <int Dim>
class LatentHeatModel {
public:
    virtual ~LatentHeatModel() = default;

    // Whether C varies beyond the phase's constant: then C is written, and rho C and the
    // operator's bound are refreshed every step.
    virtual bool capacityVaries() const = 0;
    // Before the initial state is read: the fields this model owns.
    virtual void registerFields(Simulation<Dim>& sim) {}
    // After the initial state is read, before heat conduction builds its operator.
    virtual void initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat) = 0;
    // This model's part of the resolved-settings block, printed ahead of heat conduction's.
    virtual void describe(Log& log) const {}

    // preStep, before rho C is refreshed: the capacity field C of this step.
    virtual void capacity(Simulation<Dim>& sim, HeatConduction<Dim>& heat) = 0;
    virtual TimeStepLimit maxDeltaT(const Simulation<Dim>& sim) const { return {}; }
    // The heat hook: T^{n+1}. By default the conduction step of heat on the capacity field C.
    virtual void updateTemperature(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt);
    // The phase hook (after flow's advect): phase flip and state fields.
    virtual void phase(Simulation<Dim>& sim, HeatConduction<Dim>& heat) {}

    virtual std::string progress() const { return {}; }
    virtual std::string timingSummary() const { return {}; }
};

extern template class LatentHeatModel<2>;
extern template class LatentHeatModel<3>;

}  // namespace spherule
