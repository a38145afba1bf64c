#include "physics/flow/SolidMotionStep.hpp"

#include "core/Format.hpp"
#include "particles/FieldNames.hpp"

namespace spherule {

template <int Dim>
SolidMotionStep<Dim>::SolidMotionStep(const Simulation<Dim>& sim, const FlowSettings& settings)
    : solidMotion_(settings.solidMotion), advection_(settings.advection), phase_(sim.fields.phase)
{
}

template <int Dim>
void SolidMotionStep<Dim>::registerFields(Simulation<Dim>& sim)
{
    velocity_ = sim.particles.addVector(fieldName::velocity);
    startVelocity_ = sim.particles.addVector(fieldName::startVelocity, false);
    motion_ = sim.particles.addInt(fieldName::motion, 0, false);
    rigidLag_ = sim.particles.addVector(fieldName::rigidLag, false);
}

template <int Dim>
void SolidMotionStep<Dim>::classify(Simulation<Dim>& sim)
{
    const auto& phase = sim.particles[phase_];
    auto& motion = sim.particles[motion_];
    rigid_.resize(phase.size());
    anyRigid_ = false;
    for (std::size_t a = 0; a < phase.size(); ++a) {
        const Motion m = motionOf(phase[a], solidMotion_);
        motion[a] = static_cast<std::int64_t>(m);
        rigid_[a] = m == Motion::rigid;
        anyRigid_ = anyRigid_ || rigid_[a];
    }
}

// Rigid bodies enter the PPE as a liquid in their motion would: with the velocity lag of
// RigidBodies::advect (the centripetal acceleration that r += dt u leaves to the projection).
// Without it the core's PPE source is zero and its pressure flat (measured -0.02 against the
// exact -0.5 at the centre of a spinning grain). Not in the viscous step: there the rigid motion
// is an exact null mode, and the lag would put the solver tolerance (1e-8) into the body's
// momenta. A particle melted since keeps it, as a liquid would; solidMotion() removes it from
// the bodies again. Runs ahead of ProjectionStep in the projection hook (Modules.cpp).
template <int Dim>
void SolidMotionStep<Dim>::projection(Simulation<Dim>& sim, double dt)
{
    if (!lagCarried_) return;
    auto& U = sim.particles[velocity_];
    const auto& lag = sim.particles[rigidLag_];
    for (std::size_t a = 0; a < U.size(); ++a) U[a] += lag[a];
}

// SPEC.md section 7, rigid: the solid bodies are relabelled every step (the phase may have
// changed) and take the rigid motion with their particles' projected momenta.
template <int Dim>
void SolidMotionStep<Dim>::solidMotion(Simulation<Dim>& sim, double dt)
{
    if (!anyRigid_) return;
    Stopwatch watch;
    auto& U = sim.particles[velocity_];
    if (lagCarried_) {  // the lag is no motion of the body (see projection())
        const auto& lag = sim.particles[rigidLag_];
        for (std::size_t a = 0; a < U.size(); ++a)
            if (rigid_[a]) U[a] -= lag[a];
    }
    bodies_.project(sim, rigid_, U);
    seconds_ += watch.seconds();
}

// Rigid bodies: rotation about the centroid by omega dt, so that they stay rigid to round-off
// (RigidBodies); U becomes their rigid motion at the new positions.
template <int Dim>
void SolidMotionStep<Dim>::advect(Simulation<Dim>& sim, double dt)
{
    lagCarried_ = anyRigid_;
    if (!anyRigid_) return;
    Stopwatch watch;
    bodies_.advect(sim, sim.particles.positions(), sim.particles[velocity_],
                   advection_ == Advection::trapezoidal ? &sim.particles[startVelocity_] : nullptr, dt,
                   sim.particles[rigidLag_]);
    seconds_ += watch.seconds();
}

template <int Dim>
std::string SolidMotionStep<Dim>::progress() const
{
    return anyRigid_ ? "bodies " + std::to_string(bodies_.count()) : std::string();
}

template <int Dim>
std::string SolidMotionStep<Dim>::timingSummary() const
{
    return anyRigid_ || seconds_ > 0 ? "  solidMotion: rigid bodies " + formatNumber(seconds_, 4) + " s\n" : std::string();
}

template class SolidMotionStep<2>;
template class SolidMotionStep<3>;

}  // namespace spherule
