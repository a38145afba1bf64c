#include "physics/flow/FlowState.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/Format.hpp"
#include "particles/FieldNames.hpp"

namespace spherule {

template <int Dim>
FlowState<Dim>::FlowState(const Simulation<Dim>& sim, const FlowSettings& settings,
                          std::shared_ptr<FlowGuard<Dim>> guard)
    : settings_(settings), factors_(sim.schemes.timeStep), h_(sim.kernel.h()), guard_(std::move(guard))
{
    for (int d = 0; d < 3; ++d) {
        if (d >= Dim && settings_.g[d] != 0)
            throw Error(SourceLocation{"constant/g", 0, 0}, "value", "a 2D case takes no z component of gravity");
        gravityMagnitude_ += settings_.g[d] * settings_.g[d];
    }
    gravityMagnitude_ = std::sqrt(gravityMagnitude_);
}

template <int Dim>
void FlowState<Dim>::registerFields(Simulation<Dim>& sim)
{
    velocity_ = sim.particles.addVector(fieldName::velocity);
    pressure_ = sim.particles.addScalar(fieldName::pressure);
    startVelocity_ = sim.particles.addVector(fieldName::startVelocity, false);
    guard_->setFields(velocity_, startVelocity_);
}

template <int Dim>
void FlowState<Dim>::initialise(Simulation<Dim>& sim)
{
    const auto& U = sim.particles[velocity_];
    const auto& p = sim.particles[pressure_];
    for (std::size_t a = 0; a < U.size(); ++a)
        if (!U[a].allFinite() || !std::isfinite(p[a]))
            throw Error("flow: initial U or p of particle " + std::to_string(sim.particles.ids()[a]) + " is not finite");
    double maxSpeed = 0;
    for (const auto& u : U) maxSpeed = std::max(maxSpeed, u.norm());
    guard_->setMotion(maxSpeed, gravityMagnitude_);
    updateLimits();
}

template <int Dim>
void FlowState<Dim>::updateLimits()
{
    const double inf = std::numeric_limits<double>::infinity();
    const double speed = guard_->maxSpeed(), acceleration = guard_->maxAcceleration();
    guard_->setMotionLimits(speed > 0 ? factors_.cfl * h_ / speed : inf,
                            acceleration > 0 ? factors_.force * std::sqrt(h_ / acceleration) : inf);
}

template <int Dim>
void FlowState<Dim>::preStep(Simulation<Dim>& sim)
{
    // u^n, before `forces` changes U: the force limit and the trapezoidal advection use it.
    sim.particles[startVelocity_] = sim.particles[velocity_];
    updateLimits();
}

template <int Dim>
TimeStepLimit FlowState<Dim>::maxDeltaT(const Simulation<Dim>& sim) const
{
    guard_->checkCollapse(sim);
    TimeStepLimit limit{guard_->cflDeltaT(), "cfl"};
    if (guard_->forceDeltaT() < limit.value) limit = {guard_->forceDeltaT(), "force"};
    return limit;
}

template <int Dim>
void FlowState<Dim>::forces(Simulation<Dim>& sim, double dt)
{
    guard_->recordExceededLimits(dt);  // the first hook that sees this step's dt
}

// Next step's CFL and force limits: |u^{n+1}| and |u^{n+1} - u^n| / dt.
template <int Dim>
void FlowState<Dim>::advect(Simulation<Dim>& sim, double dt)
{
    const auto& U = sim.particles[velocity_];
    const auto& U0 = sim.particles[startVelocity_];
    double speed = 0, acceleration = 0;
    for (std::size_t a = 0; a < U.size(); ++a) {
        speed = std::max(speed, U[a].norm());
        acceleration = std::max(acceleration, (U[a] - U0[a]).norm() / dt);
    }
    guard_->setMotion(speed, std::max(acceleration, gravityMagnitude_));
}

template <int Dim>
std::string FlowState<Dim>::progress() const
{
    std::ostringstream o;
    o << std::setprecision(3) << "|u|max " << guard_->maxSpeed();
    return o.str();
}

template <int Dim>
void FlowState<Dim>::describe(Log& log) const
{
    const FlowSettings& s = settings_;
    std::ostringstream o;
    o << describeFlowOptions(s);
    o << "    initial limits   = cfl " << formatNumber(guard_->cflDeltaT()) << " s, force "
      << formatNumber(guard_->forceDeltaT()) << " s\n";
    log.stream() << o.str();
}

template class FlowState<2>;
template class FlowState<3>;

}  // namespace spherule
