#include "physics/flow/FlowGuard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "core/Format.hpp"
#include "physics/StepGuard.hpp"
#include "physics/flow/PressureProjection.hpp"
#include "physics/flow/Viscosity.hpp"

namespace spherule {

template <int Dim>
void FlowGuard<Dim>::setFields(VectorField velocity, VectorField startVelocity)
{
    velocity_ = velocity;
    startVelocity_ = startVelocity;
}

template <int Dim>
TimeStepLimit FlowGuard<Dim>::bindingLimit() const
{
    TimeStepLimit limit{cflDeltaT_, "cfl"};
    if (forceDeltaT_ < limit.value) limit = {forceDeltaT_, "force"};
    if (viscousDeltaT_ < limit.value) limit = {viscousDeltaT_, "viscous"};
    return limit;
}

template <int Dim>
void FlowGuard<Dim>::checkCollapse(const Simulation<Dim>& sim) const
{
    const TimeStepLimit limit = bindingLimit();
    if (referenceDeltaT_ > 0 && limit.value < collapsedStepFraction * referenceDeltaT_)
        throw NumericalFailure("flow: the time step collapsed: the " + limit.name + " limit is " +
                                   formatNumber(limit.value) + " s, below " + formatNumber(collapsedStepFraction) +
                                   " of maxDeltaT " +
                                   formatNumber(referenceDeltaT_) + " s (|u|max " + formatNumber(maxSpeed_) +
                                   " m/s, |a|max " + formatNumber(maxAcceleration_) + " m/s^2); " + diagnosis(0),
                               suspects(sim, 0));
}

// The landing step of an adjustable dt may exceed its bound by 1 part in 10^6 (Time::chooseDeltaT).
template <int Dim>
void FlowGuard<Dim>::recordExceededLimits(double dt)
{
    auto record = [&](ExceededLimit& e, double limit) {
        if (!(dt > limit * (1 + 1e-6))) return;
        if (e.steps++ == 0) e = {steps_ + 1, 1, dt, limit};
    };
    record(exceededCfl_, cflDeltaT_);
    record(exceededForce_, forceDeltaT_);
    record(exceededViscous_, viscousDeltaT_);
    ++steps_;
}

// Those whose speed |u_a| or change |u_a - u_a^n| in this step stands out, at least half the
// largest and 10 times the median (SPH blow-ups start at a few particles); when no speed stands
// out so, the fastest particle, which sets the cfl limit. The solver flags non-finite values itself.
template <int Dim>
std::vector<std::size_t> FlowGuard<Dim>::suspects(const Simulation<Dim>& sim, double dt) const
{
    const auto& U = sim.particles[velocity_];
    const auto& U0 = sim.particles[startVelocity_];
    const std::size_t n = U.size();
    if (n == 0) return {};
    const bool changed = dt > 0;
    std::vector<double> speed(n), change(n, 0.0);
    // A NaN would break the ordering below: it counts as infinitely fast.
    auto magnitude = [](const Vec<Dim>& v) {
        const double m = v.norm();
        return std::isnan(m) ? std::numeric_limits<double>::infinity() : m;
    };
    for (std::size_t a = 0; a < n; ++a) {
        speed[a] = magnitude(U[a]);
        if (changed) change[a] = magnitude(U[a] - U0[a]);
    }
    // Half the largest and 10 times the median (the element of rank n/2).
    auto threshold = [](std::vector<double> values) {
        const double largest = *std::max_element(values.begin(), values.end());
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        return std::pair{largest, std::max(0.5 * largest, 10 * values[values.size() / 2])};
    };
    const auto [fastest, speedThreshold] = threshold(speed);
    const auto [largestChange, changeThreshold] = threshold(change);
    const double speedBound = std::min(speedThreshold, fastest);
    std::vector<std::size_t> out;
    for (std::size_t a = 0; a < n; ++a)
        if ((fastest > 0 && speed[a] >= speedBound) || (largestChange > 0 && change[a] >= changeThreshold))
            out.push_back(a);
    return out;
}

template <int Dim>
std::string FlowGuard<Dim>::diagnosis(double dt) const
{
    const TimeStepLimit limit = bindingLimit();
    std::ostringstream o;
    if (dt > 0) o << "dt " << formatNumber(dt) << " s; ";
    o << "binding flow limit " << limit.name << " = " << formatNumber(limit.value) << " s (cfl " << formatNumber(cflDeltaT_)
      << ", force " << formatNumber(forceDeltaT_) << ", viscous " << formatNumber(viscousDeltaT_) << ")";
    if (pressure_ && pressure_->solves() > 0) o << "; last p solve: " << pressure_->lastReport().str();
    if (viscous_ && viscous_->solves() > 0) o << "; last U solve: " << viscous_->lastReport().str();
    std::vector<std::pair<const ExceededLimit*, const char*>> exceeded;
    for (const auto& [e, name] : {std::pair{&exceededCfl_, "cfl"}, std::pair{&exceededForce_, "force"},
                                  std::pair{&exceededViscous_, "viscous"}})
        if (e->steps > 0) exceeded.emplace_back(e, name);
    std::stable_sort(exceeded.begin(), exceeded.end(),
                     [](const auto& a, const auto& b) { return a.first->firstStep < b.first->firstStep; });
    for (const auto& [e, name] : exceeded)
        o << "; dt " << formatNumber(e->deltaT) << " s exceeded the " << name << " limit " << formatNumber(e->limit)
          << " s from step " << e->firstStep << " of this run on (in " << e->steps << " step" << (e->steps == 1 ? "" : "s")
          << ")";
    return o.str();
}

template <int Dim>
void FlowGuard<Dim>::checkFinite(const Simulation<Dim>& sim, ScalarField pressure, double dt) const
{
    const auto& U = sim.particles[velocity_];
    const auto& p = sim.particles[pressure];
    for (std::size_t a = 0; a < U.size(); ++a)
        if (!U[a].allFinite() || !std::isfinite(p[a]))
            throw NumericalFailure("flow: blow-up: " + std::string(!std::isfinite(p[a]) ? "p" : "U") +
                                   " of particle " + std::to_string(sim.particles.ids()[a]) + " is not finite; " +
                                   diagnosis(dt));
}

template <int Dim>
void FlowGuard<Dim>::checkReversal(const Simulation<Dim>& sim, double dt)
{
    const auto& U = sim.particles[velocity_];
    const auto& U0 = sim.particles[startVelocity_];
    const auto& m = sim.particles[sim.fields.mass];
    double correlation = 0, start = 0;
    for (std::size_t a = 0; a < U.size(); ++a) {
        correlation += m[a] * U[a].dot(U0[a]);
        start += m[a] * U0[a].squaredNorm();
    }
    reversals_ = start > 0 && correlation < -start ? reversals_ + 1 : 0;
    if (reversals_ < reversalsToFail_) return;
    // Name the explicit term: viscosity when its energy check proves dt beyond its limit, else
    // the step's stability limit, which the solver appends (surface tension: timeStep.capillary,
    // capillaryViscous or rigidCapillary).
    const bool viscous = viscous_ && viscous_->lastEnergyRatio() > 1;
    throw NumericalFailure("flow: blow-up: for " + std::to_string(reversals_) +
                               " steps in a row the velocity reversed and grew (sum m u^{n+1}.u^n = " +
                               formatNumber(correlation / start, 4) + " sum m |u^n|^2): " +
                               (viscous ? "the explicit viscous step is beyond its stability limit (dt S/2D = " +
                                              formatNumber(viscous_->lastEnergyRatio(), 4) +
                                              " > 1); lower timeStep.viscous in system/sphSchemes"
                                        : std::string("an explicit term beyond its stability limit; lower the factor "
                                                      "of the step's stability limit (below) in system/sphSchemes timeStep")) +
                               "; " + diagnosis(dt),
                           suspects(sim, dt));
}

// A blow-up flinging particles away, or a body leaving the region the case models.
template <int Dim>
void FlowGuard<Dim>::checkEscaped(const Simulation<Dim>& sim, double dt) const
{
    const auto& domain = sim.domain;
    if (!domain.bounded) return;
    const auto& x = sim.particles.positions();
    std::vector<std::size_t> escaped;
    for (std::size_t a = 0; a < x.size(); ++a)
        for (int d = 0; d < Dim; ++d)
            if (!domain.periodic[d] && !(x[a][d] >= domain.min[d] && x[a][d] <= domain.max[d])) {
                escaped.push_back(a);
                break;
            }
    if (escaped.empty()) return;
    const std::size_t a = escaped.front();
    std::ostringstream where;
    for (int d = 0; d < Dim; ++d) where << (d ? " " : "(") << formatNumber(x[a][d]);
    where << ")";
    throw NumericalFailure("flow: particle " + std::to_string(sim.particles.ids()[a]) + " escaped the domain box of "
                               "constant/domain at " + where.str() + " (" + std::to_string(escaped.size()) +
                               " particle" + (escaped.size() == 1 ? "" : "s") + " outside); " + diagnosis(dt),
                           escaped);
}

template class FlowGuard<2>;
template class FlowGuard<3>;

}  // namespace spherule
