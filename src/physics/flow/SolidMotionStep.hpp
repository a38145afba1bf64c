#pragma once
// How solid particles move (SPEC.md section 7), flow { solidMotion rigid|fixed|viscous; }:
//   rigid:   each solid body (RigidBodies) takes the rigid motion with its particles' projected
//            momenta (solidMotion hook) and moves by the exact rigid update (advect hook);
//   fixed:   solids stay at rest (every flow operator skips them: field `motion`);
//   viscous: solids are a liquid of viscosity solid.mu (nothing to do here).
// It classifies every particle (field `motion`, from the phase) for the other flow modules. A
// rigid body enters the next PPE with the velocity lag of the rigid update (field `rigidLag`,
// added to U in the projection hook ahead of ProjectionStep, removed again before the bodies
// take their rigid motion).
#include <cstdint>
#include <memory>

#include "physics/PhysicsModule.hpp"
#include "physics/flow/FlowSettings.hpp"
#include "physics/flow/RigidBodies.hpp"

namespace spherule {

// The motion of one particle: the value of field `motion`.
enum class Motion : std::int64_t { free = 0, fixed = 1, rigid = 2 };

// SPEC.md section 7: phase 0 is solid; solidMotion decides what a solid does.
inline Motion motionOf(std::int64_t phase, SolidMotion solidMotion)
{
    if (phase != 0) return Motion::free;
    if (solidMotion == SolidMotion::fixed) return Motion::fixed;
    if (solidMotion == SolidMotion::rigid) return Motion::rigid;
    return Motion::free;
}

template <int Dim>
class SolidMotionStep : public PhysicsModule<Dim> {
public:
    SolidMotionStep(const Simulation<Dim>& sim, const FlowSettings& settings);

    std::string name() const override { return "solidMotion"; }
    void registerFields(Simulation<Dim>& sim) override;
    void initialise(Simulation<Dim>& sim) override { classify(sim); }
    void describe(Log& log) const override {}
    void preStep(Simulation<Dim>& sim) override { classify(sim); }
    void projection(Simulation<Dim>& sim, double dt) override;
    void solidMotion(Simulation<Dim>& sim, double dt) override;
    void advect(Simulation<Dim>& sim, double dt) override;
    std::string progress() const override;
    std::string timingSummary() const override;

    const RigidBodies<Dim>& rigidBodies() const { return bodies_; }

private:
    // Field `motion` from the phase (the phase may have changed since the last step).
    void classify(Simulation<Dim>& sim);

    SolidMotion solidMotion_;
    Advection advection_;
    IntField phase_, motion_;
    VectorField velocity_, startVelocity_, rigidLag_;
    std::vector<char> rigid_;
    bool anyRigid_ = false;
    bool lagCarried_ = false;  // rigidLag holds the last rigid update's lag
    RigidBodies<Dim> bodies_;
    double seconds_ = 0;
};

extern template class SolidMotionStep<2>;
extern template class SolidMotionStep<3>;

}  // namespace spherule
