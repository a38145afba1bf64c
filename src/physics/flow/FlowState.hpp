#pragma once
// The state of incompressible free-surface flow (SPEC.md section 5): owns the velocity U, the
// gauge pressure p and u^n (field U0, captured before `forces` changes U), and the time-step
// limits of the particles' motion (SPEC.md section 9): C_cfl h/|u|max and C_f sqrt(h/|a|max).
// The operators of the step are modules of their own, in the order of the step (Modules.cpp):
//   forces:      ProjectionStep (incremental -dt grad p^n/rho), BodyForce (gravity), surface tension
//   viscosity:   ViscousStep (implicit paper eq. 17 or explicit eq. 8, u* -> u**)
//   projection:  ProjectionStep (PPE paper eq. 10 or the exact projection; u^{n+1} = u** - dt grad p/rho)
//   solidMotion: SolidMotionStep (rigid bodies, SPEC.md section 7)
//   advect:      SolidMotionStep (rigid update), AdvectionStep (r += dt u, shifting)
// They share the fields above and one FlowGuard, which names every limit when a run fails.
#include <memory>

#include "physics/PhysicsModule.hpp"
#include "physics/flow/FlowGuard.hpp"
#include "physics/flow/FlowSettings.hpp"

namespace spherule {

template <int Dim>
class FlowState : public PhysicsModule<Dim> {
public:
    FlowState(const Simulation<Dim>& sim, const FlowSettings& settings, std::shared_ptr<FlowGuard<Dim>> guard);

    std::string name() const override { return "flow"; }
    void registerFields(Simulation<Dim>& sim) override;
    void initialise(Simulation<Dim>& sim) override;
    void describe(Log& log) const override;
    bool movesParticles() const override { return true; }

    void preStep(Simulation<Dim>& sim) override;
    TimeStepLimit maxDeltaT(const Simulation<Dim>& sim) const override;
    void forces(Simulation<Dim>& sim, double dt) override;
    // First of the advect hooks: u^{n+1} is final, the next step's cfl and force limits are taken.
    void advect(Simulation<Dim>& sim, double dt) override;
    std::string progress() const override;

private:
    void updateLimits();

    FlowSettings settings_;
    TimeStepFactors factors_;
    double h_ = 0;
    double gravityMagnitude_ = 0;
    std::shared_ptr<FlowGuard<Dim>> guard_;
    VectorField velocity_, startVelocity_;
    ScalarField pressure_;
};

extern template class FlowState<2>;
extern template class FlowState<3>;

}  // namespace spherule
