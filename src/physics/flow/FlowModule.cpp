#include "physics/flow/FlowModule.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "core/Format.hpp"

namespace spherule {

namespace {
constexpr int solidPhase = 0;
}  // namespace

template <int Dim>
FlowModule<Dim>::FlowModule(const Simulation<Dim>& sim)
    : settings_(readFlowSettings(sim.caseDir, sim.physics)),
      factors_(sim.schemes.timeStep),
      h_(sim.kernel.h()),
      viscous_(settings_),
      pressure_(settings_)
{
    for (int d = 0; d < 3; ++d) {
        if (d >= Dim && settings_.g[d] != 0)
            throw Error(SourceLocation{"constant/g", 0, 0}, "value", "a 2D case takes no z component of gravity");
        gravityMagnitude_ += settings_.g[d] * settings_.g[d];
    }
    gravityMagnitude_ = std::sqrt(gravityMagnitude_);
}

template <int Dim>
FlowModule<Dim>::~FlowModule() = default;

template <int Dim>
void FlowModule<Dim>::registerFields(Simulation<Dim>& sim)
{
    velocity_ = sim.particles.addVector("U");
    pressureField_ = sim.particles.addScalar("p");
    pressureGradient_ = sim.particles.addVector("gradP");
    // The number density the density-invariance source holds each particle to (SPEC.md 5):
    // written, so that a restart keeps it.
    if (settings_.densityInvariance > 0) referenceShepard_ = sim.particles.addScalar("shepard0");
}

template <int Dim>
void FlowModule<Dim>::updateProperties(const Simulation<Dim>& sim)
{
    const auto& phase = sim.particles[sim.fields.phase];
    const std::size_t n = phase.size();
    mu_.resize(n);
    fixed_.resize(n);
    rigid_.resize(n);
    anyFixed_ = false;
    anyRigid_ = false;
    // SPEC.md section 7. Rigid solids take liquid.mu in the viscous system: the pairs between
    // liquid and body then carry the liquid's viscosity, as SPH no-slip walls do (Morris et
    // al. 1997). The rigid projection after the PPE removes whatever deformation the body
    // took; solid.mu plays no part.
    for (std::size_t a = 0; a < n; ++a) {
        const bool solid = phase[a] == solidPhase;
        fixed_[a] = solid && settings_.solidMotion == SolidMotion::fixed;
        rigid_[a] = solid && settings_.solidMotion == SolidMotion::rigid;
        mu_[a] = solid && !rigid_[a] ? settings_.muSolid : settings_.muLiquid;
        anyFixed_ = anyFixed_ || fixed_[a];
        anyRigid_ = anyRigid_ || rigid_[a];
    }
}

template <int Dim>
void FlowModule<Dim>::initialise(Simulation<Dim>& sim)
{
    const auto& phase = sim.particles[sim.fields.phase];
    const auto& U = sim.particles[velocity_];
    const auto& p = sim.particles[pressureField_];
    for (std::size_t a = 0; a < phase.size(); ++a)
        if (!U[a].allFinite() || !std::isfinite(p[a]))
            throw Error("flow: initial U or p of particle " + std::to_string(sim.particles.ids()[a]) + " is not finite");
    // SPEC.md section 7: a viscous solid should be >= 1e3 times as viscous as the liquid
    // (mu_solid <= mu_liquid is an input error, thrown by readFlowSettings).
    if (settings_.solidMotion == SolidMotion::viscous && settings_.muSolid < 1e3 * settings_.muLiquid)
        sim.log.warning("constant/transportProperties: solid.mu: solidMotion viscous with solid.mu " +
                        formatNumber(settings_.muSolid) + " Pa s, only " + formatNumber(settings_.muSolid / settings_.muLiquid, 3) +
                        " times liquid.mu: the solid will deform (SPEC.md section 7 recommends >= 1e3)");
    // SPEC.md 8: the pair force's cohesion pressure (~7 sigma/H) turns the second-order area
    // change the uncorrected projection allows a deformed drop into a ~40% loss of the capillary
    // force (S2 period 1.27x at R/dx 20; 0.94x with both set).
    std::string areaLosing;
    if (settings_.projection != ProjectionScheme::exact) areaLosing = "projection approximate";
    if (!settings_.gradientCorrection) areaLosing += (areaLosing.empty() ? "" : " and ") + std::string("gradientCorrection off");
    if (sim.physics.surfaceTension.on && !areaLosing.empty())
        sim.log.warning("constant/physicsProperties: flow: surfaceTension with " + areaLosing +
                        ": a deformed drop does not keep its area and the capillary force comes out ~40% weak "
                        "(SPEC.md 8); set flow { gradientCorrection on; projection exact; } with p { solver CHOLMOD; }");
    if (referenceShepard_) {
        auto& n0 = sim.particles[*referenceShepard_];
        if (std::all_of(n0.begin(), n0.end(), [](double v) { return v == 0; })) n0 = sim.freeSurface.shepard();
    }
    updateProperties(sim);
    viscous_.update(sim, mu_, fixed_);
    maxAcceleration_ = gravityMagnitude_;
    maxSpeed_ = 0;
    for (const auto& u : U) maxSpeed_ = std::max(maxSpeed_, u.norm());
    updateLimits(sim);
}

template <int Dim>
void FlowModule<Dim>::updateLimits(const Simulation<Dim>& sim)
{
    const double inf = std::numeric_limits<double>::infinity();
    cflDeltaT_ = maxSpeed_ > 0 ? factors_.cfl * h_ / maxSpeed_ : inf;
    forceDeltaT_ = maxAcceleration_ > 0 ? factors_.force * std::sqrt(h_ / maxAcceleration_) : inf;
    viscousDeltaT_ = settings_.viscosity == ViscosityScheme::explicitEuler
                         ? factors_.viscous * viscous_.gershgorinDeltaT()
                         : inf;
    limit_ = {cflDeltaT_, "cfl"};
    if (forceDeltaT_ < limit_.value) limit_ = {forceDeltaT_, "force"};
    if (viscousDeltaT_ < limit_.value) limit_ = {viscousDeltaT_, "viscous"};
}

template <int Dim>
void FlowModule<Dim>::preStep(Simulation<Dim>& sim)
{
    Stopwatch watch;
    // u^n, before `forces` changes U: the force limit and the trapezoidal advection use it.
    oldVelocity_ = sim.particles[velocity_];
    // The neighbour list was rebuilt (particles moved): refresh the viscous pair terms.
    updateProperties(sim);
    viscous_.update(sim, mu_, fixed_);
    updateLimits(sim);
    propertySeconds_ += watch.seconds();
}

template <int Dim>
TimeStepLimit FlowModule<Dim>::maxDeltaT(const Simulation<Dim>& sim) const
{
    if (settings_.referenceDeltaT > 0 && limit_.value < 1e-12 * settings_.referenceDeltaT)
        throw NumericalFailure("flow: the time step collapsed: the " + limit_.name + " limit is " +
                                   formatNumber(limit_.value) + " s, below 1e-12 of maxDeltaT " +
                                   formatNumber(settings_.referenceDeltaT) + " s (|u|max " + formatNumber(maxSpeed_) +
                                   " m/s, |a|max " + formatNumber(maxAcceleration_) + " m/s^2); " + diagnosis(0),
                               suspects(sim, 0));
    return limit_;
}

// With a fixed dt (adjustTimeStep no) the step may exceed this step's limits; the landing
// step of an adjustable one may exceed its bound by 1 part in 10^6 (Time::chooseDeltaT).
template <int Dim>
void FlowModule<Dim>::recordExceededLimits(double dt)
{
    auto record = [&](ExceededLimit& e, double limit) {
        if (!(dt > limit * (1 + 1e-6))) return;
        if (e.steps++ == 0) e = {steps_ + 1, 1, dt, limit};
    };
    record(exceededCfl_, cflDeltaT_);
    record(exceededForce_, forceDeltaT_);
    record(exceededViscous_, viscousDeltaT_);
}

// The particles a failure is blamed on while U is finite (the solver flags non-finite values
// itself; CASES.md "Output"): those whose speed |u_a| or change |u_a - u_a^n| in this step
// stands out, at least half the largest and 10 times the median (SPH blow-ups start at a few
// particles); when no speed stands out so, the fastest particle, which sets the cfl limit.
template <int Dim>
std::vector<std::size_t> FlowModule<Dim>::suspects(const Simulation<Dim>& sim, double dt) const
{
    const auto& U = sim.particles[velocity_];
    const std::size_t n = U.size();
    if (n == 0) return {};
    const bool changed = dt > 0 && oldVelocity_.size() == n;
    std::vector<double> speed(n), change(n, 0.0);
    // A NaN would break the ordering below: it counts as infinitely fast.
    auto magnitude = [](const Vec<Dim>& v) {
        const double m = v.norm();
        return std::isnan(m) ? std::numeric_limits<double>::infinity() : m;
    };
    for (std::size_t a = 0; a < n; ++a) {
        speed[a] = magnitude(U[a]);
        if (changed) change[a] = magnitude(U[a] - oldVelocity_[a]);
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
std::string FlowModule<Dim>::diagnosis(double dt) const
{
    std::ostringstream o;
    if (dt > 0) o << "dt " << formatNumber(dt) << " s; ";
    o << "binding flow limit " << limit_.name << " = " << formatNumber(limit_.value) << " s (cfl " << formatNumber(cflDeltaT_)
      << ", force " << formatNumber(forceDeltaT_) << ", viscous " << formatNumber(viscousDeltaT_) << ")";
    if (pressure_.solves() > 0) o << "; last p solve: " << pressure_.lastReport().str();
    if (viscous_.solves() > 0) o << "; last U solve: " << viscous_.lastReport().str();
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
void FlowModule<Dim>::viscosity(Simulation<Dim>& sim, double dt)
{
    auto& U = sim.particles[velocity_];
    try {
        viscous_.step(sim, U, oldVelocity_, dt);  // u** from u*: the forces are on the right-hand side (SPEC.md 6)
    } catch (const Error& e) {
        throw NumericalFailure("flow: the viscous solve failed: " + std::string(e.what()) + "; " + diagnosis(dt),
                               suspects(sim, dt));
    }
    // Beyond its true stability limit forward Euler grows the operator's top modes; the lattice
    // scrambles, the force limit then caps dt and a run can go on without ever becoming
    // non-finite (S3 disc at timeStep.viscous 3: |u|max ~5 against 0.003). The energy check
    // (Viscosity.hpp) cannot fire within the limit, so it stops the run at the start.
    if (viscous_.consecutiveEnergyGains() >= unstableViscousSteps) {
        // A fixed dt beyond the Gershgorin limit is the user's deltaT, else the factor let it through.
        const std::string remedy = exceededViscous_.steps > 0
                                       ? "lower deltaT in system/controlDict"
                                       : "lower timeStep.viscous in system/sphSchemes (now " +
                                             formatNumber(factors_.viscous) + ")";
        throw NumericalFailure("flow: blow-up: the explicit viscous step added kinetic energy in " +
                                   std::to_string(unstableViscousSteps) + " steps in a row (dt S/2D = " +
                                   formatNumber(viscous_.lastEnergyRatio()) +
                                   " > 1: dt is beyond 2/lambda_max of the viscous operator); " + remedy +
                                   " or set flow { viscosity implicit; }; " + diagnosis(dt),
                               suspects(sim, dt));
    }
}

template <int Dim>
void FlowModule<Dim>::forces(Simulation<Dim>& sim, double dt)
{
    recordExceededLimits(dt);  // the first hook that sees this step's dt
    if (settings_.incrementalPressure)
        pressure_.subtractPressureGradient(sim, sim.particles[velocity_], sim.particles[pressureField_], dt, fixed_);
    if (!settings_.gravity) return;
    Stopwatch watch;
    Vec<Dim> g;
    for (int d = 0; d < Dim; ++d) g[d] = settings_.g[d];
    auto& U = sim.particles[velocity_];
    for (std::size_t a = 0; a < U.size(); ++a)
        if (!fixed_[a]) U[a] += dt * g;  // u* = u^n + dt g (SPEC.md section 5, step 1)
    forceSeconds_ += watch.seconds();
}

template <int Dim>
void FlowModule<Dim>::checkFinite(const Simulation<Dim>& sim, double dt) const
{
    const auto& U = sim.particles[velocity_];
    const auto& p = sim.particles[pressureField_];
    for (std::size_t a = 0; a < U.size(); ++a)
        if (!U[a].allFinite() || !std::isfinite(p[a]))
            throw NumericalFailure("flow: blow-up: " + std::string(!std::isfinite(p[a]) ? "p" : "U") +
                                   " of particle " + std::to_string(sim.particles.ids()[a]) + " is not finite; " +
                                   diagnosis(dt));
}

// A particle outside the box of constant/domain on a non-periodic axis has escaped (a
// blow-up flinging particles away, or a body leaving the region the case models).
template <int Dim>
void FlowModule<Dim>::checkEscaped(const Simulation<Dim>& sim, double dt) const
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

template <int Dim>
void FlowModule<Dim>::projection(Simulation<Dim>& sim, double dt)
{
    auto& U = sim.particles[velocity_];
    auto& p = sim.particles[pressureField_];
    // Rigid bodies enter the PPE as a liquid in their motion would: with the velocity lag of
    // RigidBodies::advect (the centripetal acceleration that r += dt u leaves to the
    // projection). Without it the core's PPE source is zero and its pressure flat (measured
    // -0.02 against the exact -0.5 at the centre of a spinning grain). Not in the viscous
    // step: there the rigid motion is an exact null mode, and the lag would put the solver
    // tolerance (1e-8) into the body's momenta. A particle melted since keeps it, as a liquid
    // would; solidMotion() removes it from the bodies again.
    if (rigidLag_.size() == U.size())
        for (std::size_t a = 0; a < U.size(); ++a) U[a] += rigidLag_[a];
    try {
        pressure_.project(sim, U, p, dt, fixed_, mu_);
    } catch (const Error& e) {
        throw NumericalFailure("flow: the pressure solve failed: " + std::string(e.what()) + "; " + diagnosis(dt),
                               suspects(sim, dt));
    }
    checkFinite(sim, dt);
    updateMotionLimits(U, dt);
    ++steps_;
}

// gradP = rho_a (grad p / rho)_a: the symmetric (corrected) gradient of the last step's total
// pressure on its neighbour list, the force per volume that step's projection applied. With the
// exact projection p itself carries G's checkerboard null modes (SPEC.md 5: G p = 0, they move
// nothing), which can dwarf its mean; gradP is free of them and is the measure to integrate.
template <int Dim>
void FlowModule<Dim>::prepareOutput(Simulation<Dim>& sim)
{
    if (pressure_.solves() == 0) return;  // no projection yet: the last written gradP stands
    pressure_.pressureGradient(sim, sim.particles[pressureField_], sim.particles[pressureGradient_]);
}

// Next step's CFL and force limits: |u^{n+1}| and |u^{n+1} - u^n| / dt.
template <int Dim>
void FlowModule<Dim>::updateMotionLimits(const std::vector<Vec<Dim>>& U, double dt)
{
    double speed = 0, acceleration = 0;
    for (std::size_t a = 0; a < U.size(); ++a) {
        speed = std::max(speed, U[a].norm());
        acceleration = std::max(acceleration, (U[a] - oldVelocity_[a]).norm() / dt);
    }
    maxSpeed_ = speed;
    maxAcceleration_ = std::max(acceleration, gravityMagnitude_);
}

// SPEC.md section 7, rigid: the solid bodies are relabelled every step (the phase may have
// changed) and take the rigid motion with their particles' projected momenta.
template <int Dim>
void FlowModule<Dim>::solidMotion(Simulation<Dim>& sim, double dt)
{
    if (!anyRigid_) return;
    Stopwatch watch;
    auto& U = sim.particles[velocity_];
    if (rigidLag_.size() == U.size())  // the lag is no motion of the body (see projection())
        for (std::size_t a = 0; a < U.size(); ++a)
            if (rigid_[a]) U[a] -= rigidLag_[a];
    bodies_.project(sim, rigid_, U);
    updateMotionLimits(U, dt);
    rigidSeconds_ += watch.seconds();
}

template <int Dim>
void FlowModule<Dim>::advect(Simulation<Dim>& sim, double dt)
{
    Stopwatch watch;
    auto& x = sim.particles.positions();
    const auto& U = sim.particles[velocity_];
    if (settings_.shifting) computeShift(sim, dt);
    for (std::size_t a = 0; a < x.size(); ++a) {
        if (fixed_[a] || rigid_[a]) continue;
        if (settings_.shifting) x[a] += shift_[a];
        // SPEC.md section 5, step 5. The trapezoidal rule moves with a velocity the projection
        // never made divergence-free, which grows a rigid rotation's angular momentum by
        // dt Omega^2 / 2 per unit time (F3); the default moves with u^{n+1}.
        if (settings_.advection == Advection::implicit)
            x[a] += dt * U[a];
        else
            x[a] += 0.5 * dt * (oldVelocity_[a] + U[a]);
        sim.domain.wrap(x[a]);
    }
    // Rigid bodies: rotation about the centroid by omega dt, so that they stay rigid to
    // round-off (RigidBodies); U becomes their rigid motion at the new positions.
    if (anyRigid_)
        bodies_.advect(sim, x, sim.particles[velocity_],
                       settings_.advection == Advection::trapezoidal ? &oldVelocity_ : nullptr, dt, rigidLag_);
    else
        rigidLag_.clear();
    checkEscaped(sim, dt);
    advectSeconds_ += watch.seconds();
}

// Fickian particle shifting (Lind et al. 2012, with the velocity scaling of Skillen et al.
// 2013; SPEC.md section 5): delta r_a = -D grad C_a, C_a = sum_b V_b W_ab, D = 2 h |u|max dt,
// so delta r vanishes with dt and D is ~0.5 h^2 at the CFL limit. The global |u|max, not
// |u_a|: the lattice degenerates first at the stagnation points, where u_a = 0.
// On gated free-surface particles grad C is mostly the truncation of the support: only the
// part tangential to the surface (normal -grad C / |grad C|) is kept. Capped at 0.1 h.
template <int Dim>
void FlowModule<Dim>::computeShift(const Simulation<Dim>& sim, double dt)
{
    const auto& nl = sim.neighbours;
    const auto& V = sim.volume;
    const auto& U = sim.particles[velocity_];
    const auto& gate = sim.freeSurface.gate();
    const std::size_t n = U.size();
    const double maxShift = 0.1 * h_;
    // Lind et al.'s anti-clumping weight 1 + 0.2 (W_ab / W(dx))^4 repels pairs closer than dx.
    const double inverseWdx = 1.0 / sim.kernel.W(sim.dx);
    shift_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        Vec<Dim> gradC = Vec<Dim>::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const double ratio = nl.W[q] * inverseWdx;
            const double ratio2 = ratio * ratio;
            gradC += V[nl.neighbour[q]] * (1.0 + 0.2 * ratio2 * ratio2) * nl.gradW[q];
        }
        Vec<Dim> shift = -2.0 * h_ * maxSpeed_ * dt * gradC;
        if (gate[a] > 0) {
            const double norm = gradC.norm();
            if (norm > 0) {
                const Vec<Dim> normal = gradC / norm;
                shift -= shift.dot(normal) * normal;
            }
        }
        const double length = shift.norm();
        if (length > maxShift) shift *= maxShift / length;
        shift_[a] = shift;
    }
}

template <int Dim>
std::string FlowModule<Dim>::progress() const
{
    std::ostringstream o;
    o << std::setprecision(3);
    if (pressure_.solves() > 0)
        o << "p: " << pressure_.lastReport().iterations << " it, res " << pressure_.lastReport().residual;
    if (viscous_.solvedThisStep())
        o << "  U: " << viscous_.lastReport().iterations << " it, res " << viscous_.lastReport().residual;
    o << "  |u|max " << maxSpeed_;
    if (anyRigid_) o << "  bodies " << bodies_.count();
    return o.str();
}

template <int Dim>
std::string FlowModule<Dim>::timingSummary() const
{
    std::ostringstream o;
    auto each = [](long long its, long long n) { return formatNumber(n > 0 ? static_cast<double>(its) / n : 0.0, 4); };
    o << "  flow: viscous terms " << formatNumber(propertySeconds_, 4) << " s, viscous assembly "
      << formatNumber(viscous_.assemblySeconds(), 4) << " s, U solve " << formatNumber(viscous_.solveSeconds(), 4) << " s ("
      << viscous_.solves() << " solves, " << each(viscous_.iterations(), viscous_.solves()) << " iterations each, "
      << viscous_.method() << ")\n";
    if (settings_.viscosity == ViscosityScheme::explicitEuler)
        o << "        explicit viscous step: largest dt S/2D " << formatNumber(viscous_.maxEnergyRatio(), 3)
          << " (a lower bound of dt / (2/lambda_max), the true stability limit)\n";
    o << "        p assembly " << formatNumber(pressure_.assemblySeconds(), 4) << " s, p preconditioner "
      << formatNumber(pressure_.computeSeconds(), 4) << " s, p solve " << formatNumber(pressure_.solveSeconds(), 4) << " s ("
      << pressure_.solves() << " solves, " << each(pressure_.iterations(), pressure_.solves())
      << " iterations each, " << pressure_.method() << "), gradient " << formatNumber(pressure_.correctSeconds(), 4)
      << " s, forces " << formatNumber(forceSeconds_, 4) << " s, rigid bodies " << formatNumber(rigidSeconds_, 4)
      << " s, advection " << formatNumber(advectSeconds_, 4) << " s\n";
    return o.str();
}

template <int Dim>
void FlowModule<Dim>::describe(Log& log) const
{
    const FlowSettings& s = settings_;
    std::ostringstream o;
    o << "  flow                 { viscosity " << viscositySchemeName(s.viscosity) << "; viscousOperator "
      << viscousOperatorName(s.viscousOperator) << "; solidMotion " << solidMotionName(s.solidMotion)
      << "; shifting " << (s.shifting ? "on" : "off") << "; advection " << advectionName(s.advection)
      << "; projection " << (s.projection == ProjectionScheme::exact ? "exact" : "approximate")
      << "; gradientCorrection " << (s.gradientCorrection ? "on" : "off") << "; densityInvariance "
      << formatNumber(s.densityInvariance) << "; artificialStress " << formatNumber(s.artificialStress)
      << "; incrementalPressure " << (s.incrementalPressure ? "on" : "off");
    if (s.incrementalPressure) o << "; pressureCorrection " << (s.rotationalPressure ? "rotational" : "standard");
    o << "; }\n";
    o << "    solid              mu " << formatNumber(s.muSolid) << " Pa s";
    if (s.solidMotion == SolidMotion::rigid)
        o << "; rigid bodies (solid-solid neighbour components) with their particles' linear and angular "
             "momentum, moved by the exact rigid update; in the viscous system they take liquid.mu (solid.mu plays no "
             "part)";
    o << '\n';
    o << "    liquid             mu " << formatNumber(s.muLiquid) << " Pa s\n";
    o << "    viscosityMean      " << viscosityMeanName(s.viscosityMean) << '\n';
    if (s.gravity) o << "    g                  (" << s.g[0] << ' ' << s.g[1] << ' ' << s.g[2] << ") m/s^2\n";
    if (s.projection == ProjectionScheme::exact)
        o << "    PPE                exact: G^T M G p = G^T M u** / dt (div u^{n+1} = 0 to tolerance), free surface "
             "by G's truncated sums, p0 = 0";
    else
        o << "    PPE                paper eq. 10 with u** (erratum 2), free surface by gated kernel deficiency, "
             "p0 = 0 (p is the gauge pressure)";
    o << (s.gradientCorrection ? "; kernel-gradient-corrected divergence and gradient\n" : "\n");
    o << "    closed domain      without free surface: right-hand side projected, gauge "
      << (s.pRef ? "pRef value " + formatNumber(s.pRef->value) + " Pa at the particle nearest (" + formatNumber(s.pRef->point[0]) + " " +
                       formatNumber(s.pRef->point[1]) + " " + formatNumber(s.pRef->point[2]) + ")"
                 : std::string("minimum pressure 0 (background pressure against the tensile instability)"))
      << '\n';
    o << "    advection          " << advectionName(s.advection)
      << (s.advection == Advection::implicit ? " r += dt u^{n+1}\n" : " r += dt (u^n + u^{n+1})/2\n");
    o << "    linear solvers     p { solver " << s.pSolver.solver << "; preconditioner " << s.pSolver.preconditioner
      << "; tolerance " << formatNumber(s.pSolver.tolerance) << "; maxIter " << s.pSolver.maxIter << "; }";
    if (s.viscosity == ViscosityScheme::implicitEuler)
        o << "  U { solver " << s.uSolver.solver << "; preconditioner " << s.uSolver.preconditioner << "; tolerance "
          << formatNumber(s.uSolver.tolerance) << "; maxIter " << s.uSolver.maxIter << "; }";
    o << '\n';
    o << "    explicit viscous dt= " << formatNumber(viscous_.gershgorinDeltaT()) << " s (Gershgorin, "
      << (s.viscosity == ViscosityScheme::explicitEuler ? "binding with factor " + formatNumber(factors_.viscous)
                                                        : std::string("not a limit: implicit"))
      << "; rule of thumb 0.125 h^2 rho/mu)\n";
    o << "    initial limits   = cfl " << formatNumber(cflDeltaT_) << " s, force " << formatNumber(forceDeltaT_) << " s\n";
    log.stream() << o.str();
}

template class FlowModule<2>;
template class FlowModule<3>;

}  // namespace spherule
