#pragma once
// Gravity, `gravity on;` with constant/g (SPEC.md section 5, step 1): u* = u^n + dt g on every
// particle that is not fixed. Runs in the forces hook after the incremental pressure gradient.
#include "physics/PhysicsModule.hpp"
#include "physics/flow/FlowSettings.hpp"

namespace spherule {

template <int Dim>
class BodyForce : public PhysicsModule<Dim> {
public:
    BodyForce(const Simulation<Dim>& sim, const FlowSettings& settings);

    std::string name() const override { return "gravity"; }
    void registerFields(Simulation<Dim>& sim) override;
    void describe(Log& log) const override;
    void forces(Simulation<Dim>& sim, double dt) override;
    std::string timingSummary() const override;

private:
    std::array<double, 3> g_;
    VectorField velocity_;
    IntField motion_;
    double seconds_ = 0;
};

extern template class BodyForce<2>;
extern template class BodyForce<3>;

}  // namespace spherule
