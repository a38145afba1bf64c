#include "physics/phaseChange/PhaseChange.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/Format.hpp"
#include "io/Dictionary.hpp"

namespace spherule {

const SettingsTable<PhaseChangeOptions>& phaseChangeOptionsTable()
{
    using O = PhaseChangeOptions;
    const auto enthalpy = [](const O& o) { return o.model == PhaseChangeModel::enthalpy; };
    static const SettingsTable<O> table =
        SettingsTable<O>("phaseChange", "constant/physicsProperties",
                         "`phaseChange { }`; `phaseChange on;` takes every default.")
            .choice("model", &O::model,
                    Choices<PhaseChangeModel>{{"effectiveCapacity", PhaseChangeModel::effectiveCapacity},
                                              {"enthalpy", PhaseChangeModel::enthalpy}},
                    "latent heat as an effective capacity over the band (paper eq. 15) or an enthalpy update (SPEC.md 4)")
            .choice("latentSpreading", &O::latentSpreading,
                    Choices<LatentSpreading>{{"none", LatentSpreading::none}, {"kernel", LatentSpreading::kernel}},
                    "effectiveCapacity only: the particle's own temperature, or spread by W (paper eq. 14-15)")
            .shownIf([=](const O& o) { return !enthalpy(o); })
            .scalar("tolerance", &O::tolerance, dim::any, "-", range::positive(),
                    "Picard iteration of implicit enthalpy: max |H^{k+1} - H^k| relative to L + 2 C_m dT")
            .shownIf(enthalpy)
            .integer("maxIter", &O::maxIter, range::atLeast(1), "Picard iteration of implicit enthalpy: most iterations")
            .shownIf(enthalpy);
    return table;
}

PhaseChangeOptions readPhaseChangeOptions(const ModelSwitch& phaseChange)
{
    PhaseChangeOptions o;
    if (!phaseChange.options) return o;
    const Dictionary& d = *phaseChange.options;
    phaseChangeOptionsTable().read(d, o);
    if (o.model == PhaseChangeModel::enthalpy && d.found("latentSpreading"))
        throw d.error("latentSpreading", "applies to model effectiveCapacity only");
    return o;
}

template <int Dim>
PhaseChange<Dim>::PhaseChange(const Simulation<Dim>& sim, HeatConduction<Dim>& heat)
    : options_(readPhaseChangeOptions(sim.physics.phaseChange)),
      heat_(heat),
      latentBandFactor_(sim.schemes.timeStep.latentBand),
      maxGrowth_(sim.schemes.timeStep.maxGrowth),
      implicitHeat_(heat.options().scheme == HeatScheme::implicitEuler),
      particlesMove_(sim.physics.flow.on)
{
    const ThermalProperties& p = heat.properties();
    // Range checks of L and dT are made where they are read (ThermalProperties).
    for (auto [value, key] : {std::pair{&p.Tm, "Tm"}, std::pair{&p.L, "L"}, std::pair{&p.dT, "dT"}})
        if (!*value) throw Error(p.where, key, "missing required entry (phase change is on)");
    curve_.Tm = *p.Tm;
    curve_.L = *p.L;
    curve_.dT = *p.dT;
    curve_.Cs = p.solid.C;
    curve_.Cl = p.liquid.C;
    if (options_.model == PhaseChangeModel::enthalpy) heat_.delegateUpdate();
}

template <int Dim>
void PhaseChange<Dim>::registerFields(Simulation<Dim>& sim)
{
    liquidFraction_ = sim.particles.addScalar("liquidFraction");
    latentEnergy_ = sim.particles.addScalar("latentEnergy");      // m L f (J)
    sensibleEnergy_ = sim.particles.addScalar("sensibleEnergy");  // m H_sensible(T) (J)
}

template <int Dim>
void PhaseChange<Dim>::initialise(Simulation<Dim>& sim)
{
    // The heat module registers T and C after this module's registerFields.
    temperature_ = *sim.particles.findScalar("T");
    capacity_ = *sim.particles.findScalar("C");
    const auto& T = sim.particles[temperature_];
    const std::size_t n = T.size();
    if (n > 0) {
        const auto [lo, hi] = std::minmax_element(T.begin(), T.end());
        const double T0 = heat_.properties().T0;
        const double low = std::min(*lo, T0), high = std::max(*hi, T0);
        if (curve_.Tm < low || curve_.Tm > high)
            sim.log.warning(heat_.properties().where.str() + ": Tm: " + formatNumber(curve_.Tm) +
                            " K lies outside the range of the initial temperatures and T0 [" + formatNumber(low) + ", " +
                            formatNumber(high) + "] K: nothing will melt or freeze");
    }
    auto& C = sim.particles[capacity_];
    if (options_.model == PhaseChangeModel::enthalpy) {
        enthalpy_.resize(n);
        for (std::size_t a = 0; a < n; ++a) {
            enthalpy_[a] = curve_.enthalpy(T[a]);
            // The heat operator's stability bound uses the sensible capacity (the smallest dH/dT).
            C[a] = curve_.sensibleCapacity(T[a]);
        }
    } else {
        updateEffectiveCapacity(sim);
    }
    updateStateFields(sim);
}

// Paper eq. 15 (SPEC.md section 4): C = C_sensible(T_a) + L W_T(T_a - Tm). With
// `latentSpreading none` (the default) W_T is the particle's own: each particle then absorbs
// exactly L as it crosses the band (up to the time step). With `latentSpreading kernel` it is
// the paper's eq. 14 sum of the neighbours' W_T, Shepard-normalised (divided by
// sum_b V_b W_ab, self term included, so that a truncated support at the free surface still
// absorbs L) and added wherever it is non-zero (the paper's cut-off outside the particle's own
// band ran the front 5.4% fast). The spread sum is not a total derivative of the particle's
// own enthalpy, so it absorbs latent heat twice where a neighbour sits in the band while the
// particle waits at its edge: a solid started at Tm - dT took 11% more heat than its enthalpy
// gained, and its front lagged 2.6% (SPEC.md section 4).
template <int Dim>
void PhaseChange<Dim>::updateEffectiveCapacity(Simulation<Dim>& sim)
{
    const auto& T = sim.particles[temperature_];
    auto& C = sim.particles[capacity_];
    const auto& nl = sim.neighbours;
    const auto& V = sim.volume;
    const std::size_t n = T.size();
    bandWeight_.resize(n);
    for (std::size_t a = 0; a < n; ++a) bandWeight_[a] = curve_.bandKernel(T[a] - curve_.Tm);
    if (options_.latentSpreading == LatentSpreading::none) {
        for (std::size_t a = 0; a < n; ++a) C[a] = curve_.sensibleCapacity(T[a]) + curve_.L * bandWeight_[a];
        return;
    }
    const double W0 = sim.kernel.W0();
    for (std::size_t a = 0; a < n; ++a) {
        double weighted = V[a] * W0 * bandWeight_[a], shepard = V[a] * W0;
        for (auto p = nl.offset[a]; p < nl.offset[a + 1]; ++p) {
            const int b = nl.neighbour[p];
            weighted += V[b] * nl.W[p] * bandWeight_[b];
            shepard += V[b] * nl.W[p];
        }
        C[a] = curve_.sensibleCapacity(T[a]) + curve_.L * weighted / shepard;
    }
}

template <int Dim>
void PhaseChange<Dim>::updateHeatingRate(Simulation<Dim>& sim)
{
    const auto& T = sim.particles[temperature_];
    const auto& rho = sim.particles[sim.fields.density];
    heat_.conductionPower(sim, T, 0.0, power_);
    heatingRate_.resize(T.size());
    for (std::size_t a = 0; a < T.size(); ++a) {
        const double C = options_.model == PhaseChangeModel::enthalpy ? curve_.apparentCapacity(T[a])
                                                                       : sim.particles[capacity_][a];
        heatingRate_[a] = std::abs(power_[a]) / (rho[a] * C);
    }
    rateKnown_ = true;
}

template <int Dim>
void PhaseChange<Dim>::updateStateFields(Simulation<Dim>& sim)
{
    const auto& T = sim.particles[temperature_];
    const auto& m = sim.particles[sim.fields.mass];
    auto& phase = sim.particles[sim.fields.phase];
    auto& f = sim.particles[liquidFraction_];
    auto& latent = sim.particles[latentEnergy_];
    auto& sensible = sim.particles[sensibleEnergy_];
    const bool linear = options_.model == PhaseChangeModel::enthalpy;
    for (std::size_t a = 0; a < T.size(); ++a) {
        if (T[a] > curve_.Tm) phase[a] = 1;
        else if (T[a] < curve_.Tm) phase[a] = 0;
        f[a] = linear ? curve_.linearFraction(T[a]) : curve_.smoothFraction(T[a]);
        latent[a] = m[a] * curve_.L * f[a];
        sensible[a] = m[a] * (linear ? enthalpy_[a] - curve_.L * f[a] : curve_.sensibleEnthalpy(T[a]));
    }
}

template <int Dim>
void PhaseChange<Dim>::preStep(Simulation<Dim>& sim)
{
    Stopwatch watch;
    iteratedThisStep_ = false;
    if (options_.model == PhaseChangeModel::effectiveCapacity) {
        updateEffectiveCapacity(sim);
        // The first step: the heat operator of the initial state matches the neighbour list
        // unless particles move.
        if (!rateKnown_ && !particlesMove_) updateHeatingRate(sim);
    } else {
        const auto& T = sim.particles[temperature_];
        auto& C = sim.particles[capacity_];
        for (std::size_t a = 0; a < T.size(); ++a) C[a] = curve_.sensibleCapacity(T[a]);
    }
    seconds_ += watch.seconds();
}

// SPEC.md section 4: a step that moves T by more than dT skips the latent heat of the
// effective-capacity model; at most latentBand dT per step for particles in the band or able
// to reach it within the next step.
template <int Dim>
TimeStepLimit PhaseChange<Dim>::maxDeltaT(const Simulation<Dim>& sim) const
{
    if (options_.model != PhaseChangeModel::effectiveCapacity || !rateKnown_) return {};
    const auto& T = sim.particles[temperature_];
    const double step = latentBandFactor_ * curve_.dT;
    double limit = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < T.size() && a < heatingRate_.size(); ++a) {
        const double rate = heatingRate_[a];
        if (!(rate > 0)) continue;
        const double outside = std::max(0.0, std::abs(T[a] - curve_.Tm) - curve_.dT);
        const double reach = std::max(step, rate * maxGrowth_ * lastDeltaT_);
        if (outside <= reach) limit = std::min(limit, step / rate);
    }
    return {limit, "latentBand"};
}

template <int Dim>
void PhaseChange<Dim>::heat(Simulation<Dim>& sim, double dt)
{
    lastDeltaT_ = dt;
    if (options_.model != PhaseChangeModel::enthalpy) return;
    Stopwatch watch;
    if (implicitHeat_)
        implicitEnthalpyStep(sim, dt);
    else
        explicitEnthalpyStep(sim, dt);
    seconds_ += watch.seconds();
}

// H^{n+1} = H^n + dt power(T^n)/rho, T^{n+1} = T(H^{n+1}) (SPEC.md section 4).
template <int Dim>
void PhaseChange<Dim>::explicitEnthalpyStep(Simulation<Dim>& sim, double dt)
{
    auto& T = sim.particles[temperature_];
    const auto& rho = sim.particles[sim.fields.density];
    heat_.conductionPower(sim, T, dt, power_);
    for (std::size_t a = 0; a < T.size(); ++a) {
        enthalpy_[a] += dt * power_[a] / rho[a];
        T[a] = curve_.temperature(enthalpy_[a]);
    }
}

// Backward Euler in H: rho (H^{n+1} - H^n)/dt = power(T^{n+1}), T = T(H). Picard on the
// apparent-capacity linearisation about T^k = T(H^k):
//   rho C^k/dt (T - T^k) + rho (H^k - H^n)/dt = power(T),
// then H^{k+1} = H^n + dt power(T)/rho evaluated on the operator itself, so the energy
// balance holds to round-off at every iteration, whatever the linear-solver residual.
template <int Dim>
void PhaseChange<Dim>::implicitEnthalpyStep(Simulation<Dim>& sim, double dt)
{
    auto& T = sim.particles[temperature_];
    const auto& rho = sim.particles[sim.fields.density];
    const std::size_t n = T.size();
    Hn_ = enthalpy_;
    Hk_ = enthalpy_;
    Tk_.assign(T.begin(), T.end());
    Capp_.resize(n);
    Tstart_.resize(n);
    const double scale = curve_.L + 2 * curve_.Cm() * curve_.dT;
    int iterations = 0;
    double change = 0;
    for (;;) {
        ++iterations;
        for (std::size_t a = 0; a < n; ++a) {
            Capp_[a] = curve_.apparentCapacity(Tk_[a]);
            Tstart_[a] = Tk_[a] - (Hk_[a] - Hn_[a]) / Capp_[a];
        }
        heat_.solveBackwardEuler(sim, dt, Capp_, Tstart_, Tsolution_);
        heat_.conductionPower(sim, Tsolution_, 0.0, power_);
        change = 0;
        for (std::size_t a = 0; a < n; ++a) {
            const double H = Hn_[a] + dt * power_[a] / rho[a];
            change = std::max(change, std::abs(H - Hk_[a]));
            Hk_[a] = H;
            Tk_[a] = curve_.temperature(H);
        }
        if (change <= options_.tolerance * scale || iterations >= options_.maxIter) break;
    }
    if (change > options_.tolerance * scale) {
        ++unconverged_;
        sim.log.warning("phaseChange: enthalpy iteration not converged in " + std::to_string(iterations) +
                        " iterations (max change " + formatNumber(change / scale, 3) + " of L + 2 C_m dT)");
    }
    // The surface heat of the last solution; H is the one that solution's power gives.
    heat_.conductionPower(sim, Tsolution_, dt, power_);
    for (std::size_t a = 0; a < n; ++a) {
        enthalpy_[a] = Hn_[a] + dt * power_[a] / rho[a];
        T[a] = curve_.temperature(enthalpy_[a]);
    }
    lastIterations_ = iterations;
    lastChange_ = change / scale;
    iteratedThisStep_ = true;
    ++picardSteps_;
    picardIterations_ += iterations;
}

template <int Dim>
void PhaseChange<Dim>::phase(Simulation<Dim>& sim)
{
    Stopwatch watch;
    updateStateFields(sim);
    if (options_.model == PhaseChangeModel::effectiveCapacity) updateHeatingRate(sim);
    seconds_ += watch.seconds();
}

template <int Dim>
std::string PhaseChange<Dim>::progress() const
{
    if (!iteratedThisStep_) return {};
    std::ostringstream o;
    o << "H: " << lastIterations_ << " Picard it, change " << std::setprecision(3) << lastChange_;
    return o.str();
}

template <int Dim>
std::string PhaseChange<Dim>::timingSummary() const
{
    std::ostringstream o;
    o << "  phaseChange: " << formatNumber(seconds_, 4) << " s";
    if (picardSteps_ > 0)
        o << " (" << picardSteps_ << " implicit enthalpy steps, "
          << formatNumber(static_cast<double>(picardIterations_) / static_cast<double>(picardSteps_), 4)
          << " Picard iterations each, " << unconverged_ << " not converged)";
    o << '\n';
    return o.str();
}

template <int Dim>
void PhaseChange<Dim>::describe(Log& log) const
{
    std::ostringstream o;
    const bool enthalpy = options_.model == PhaseChangeModel::enthalpy;
    o << resolvedLine("phaseChange", phaseChangeOptionsTable().optionLine(options_));
    o << "    melting band       [" << formatNumber(curve_.Tm - curve_.dT) << ", " << formatNumber(curve_.Tm + curve_.dT) << "] K (Tm "
      << formatNumber(curve_.Tm) << ", dT " << formatNumber(curve_.dT) << "), L " << formatNumber(curve_.L) << " J/kg, C_m " << formatNumber(curve_.Cm())
      << " J/(kg K)\n";
    if (enthalpy) {
        o << "    latent release     linear over the band; apparent capacity C_m + L/(2 dT) = "
          << formatNumber(curve_.Cm() + curve_.L / (2 * curve_.dT)) << " J/(kg K)\n";
        o << "    update             "
          << (implicitHeat_ ? "backward Euler in H, Picard on the apparent capacity"
                            : "forward Euler in H (heat dt limit from the sensible capacity)")
          << '\n';
    } else {
        o << "    band kernel        1D Wendland C2 on [-dT, dT], "
          << (options_.latentSpreading == LatentSpreading::kernel
                  ? "spread by W, Shepard-normalised (paper eq. 14-15)"
                  : "the particle's own temperature (paper eq. 15)")
          << '\n';
        o << "    latentBand dt      " << formatNumber(latentBandFactor_) << " dT per step at the current heating rate\n";
    }
    const double dTw = std::abs(heat_.properties().T0 - curve_.Tm);
    if (curve_.L > 0 && dTw > 0)
        o << "    Stefan number    = " << formatNumber(curve_.Cl * dTw / curve_.L, 5) << " (C_l |T0 - Tm| / L); dT/|T0 - Tm| = "
          << formatNumber(curve_.dT / dTw, 4) << '\n';
    log.stream() << o.str();
}

template class PhaseChange<2>;
template class PhaseChange<3>;

}  // namespace spherule
