#pragma once
// The position update of the particles that move freely (SPEC.md section 5, step 5):
// r^{n+1} = r^n + dt u^{n+1} (advection implicit, the default) or dt (u^n + u^{n+1})/2
// (trapezoidal), plus the particle shift with `shifting on` (ParticleShifting), wrapped on
// periodic axes. Rigid bodies and fixed solids are SolidMotionStep's. Last of the advect hooks:
// afterwards every particle must lie in the constant/domain box (FlowGuard::checkEscaped).
#include <memory>

#include "physics/PhysicsModule.hpp"
#include "physics/flow/FlowGuard.hpp"
#include "physics/flow/FlowSettings.hpp"
#include "physics/flow/ParticleShifting.hpp"

namespace spherule {

template <int Dim>
class AdvectionStep : public PhysicsModule<Dim> {
public:
    AdvectionStep(const Simulation<Dim>& sim, const FlowSettings& settings, std::shared_ptr<FlowGuard<Dim>> guard);

    std::string name() const override { return "advection"; }
    void registerFields(Simulation<Dim>& sim) override;
    void describe(Log& log) const override;
    bool movesParticles() const override { return true; }
    void advect(Simulation<Dim>& sim, double dt) override;
    std::string timingSummary() const override;

private:
    Advection advection_;
    bool shifting_ = false;
    std::shared_ptr<FlowGuard<Dim>> guard_;
    ParticleShifting<Dim> shifter_;
    VectorField velocity_, startVelocity_;
    IntField motion_;
    double seconds_ = 0;
};

extern template class AdvectionStep<2>;
extern template class AdvectionStep<3>;

}  // namespace spherule
