#include "physics/phaseChange/EffectiveCapacity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Format.hpp"
#include "physics/heatConduction/HeatConduction.hpp"

namespace spherule {

template <int Dim>
EffectiveCapacity<Dim>::EffectiveCapacity(const Simulation<Dim>& sim, const PhaseChangeOptions& options,
                                          const ThermalProperties& properties)
    : PhaseChange<Dim>(options, properties),
      latentBandFactor_(sim.schemes.timeStep.latentBand),
      maxGrowth_(sim.schemes.timeStep.maxGrowth),
      particlesMove_(sim.physics.flow.on)
{
}

template <int Dim>
void EffectiveCapacity<Dim>::initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    this->initialiseFields(sim, heat);
    updateEffectiveCapacity(sim);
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
void EffectiveCapacity<Dim>::updateEffectiveCapacity(Simulation<Dim>& sim)
{
    const MeltingCurve& curve = this->curve_;
    const auto& T = sim.particles[this->temperature_];
    auto& C = sim.particles[this->capacity_];
    const auto& nl = sim.neighbours;
    const auto& V = sim.volume;
    const std::size_t n = T.size();
    bandWeight_.resize(n);
    for (std::size_t a = 0; a < n; ++a) bandWeight_[a] = curve.bandKernel(T[a] - curve.Tm);
    if (this->options_.latentSpreading == LatentSpreading::none) {
        for (std::size_t a = 0; a < n; ++a) C[a] = curve.sensibleCapacity(T[a]) + curve.L * bandWeight_[a];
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
        C[a] = curve.sensibleCapacity(T[a]) + curve.L * weighted / shepard;
    }
}

template <int Dim>
void EffectiveCapacity<Dim>::updateHeatingRate(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    const auto& T = sim.particles[this->temperature_];
    const auto& C = sim.particles[this->capacity_];
    const auto& rho = sim.particles[sim.fields.density];
    heat.conductionPower(sim, T, 0.0, power_);
    heatingRate_.resize(T.size());
    for (std::size_t a = 0; a < T.size(); ++a) heatingRate_[a] = std::abs(power_[a]) / (rho[a] * C[a]);
    rateKnown_ = true;
}

template <int Dim>
void EffectiveCapacity<Dim>::updateStateFields(Simulation<Dim>& sim)
{
    const MeltingCurve& curve = this->curve_;
    PhaseChange<Dim>::updateStateFields(
        sim, [&curve](std::size_t, double T) { return curve.smoothFraction(T); },
        [&curve](std::size_t, double T, double) { return curve.sensibleEnthalpy(T); });
}

template <int Dim>
void EffectiveCapacity<Dim>::capacity(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    Stopwatch watch;
    updateEffectiveCapacity(sim);
    // The first step: the heat operator of the initial state matches the neighbour list
    // unless particles move.
    if (!rateKnown_ && !particlesMove_) updateHeatingRate(sim, heat);
    this->seconds_ += watch.seconds();
}

// SPEC.md section 4: a step that moves T by more than dT skips the latent heat of the
// effective-capacity model; at most latentBand dT per step for particles in the band or able
// to reach it within the next step.
template <int Dim>
TimeStepLimit EffectiveCapacity<Dim>::maxDeltaT(const Simulation<Dim>& sim) const
{
    if (!rateKnown_) return {};
    const MeltingCurve& curve = this->curve_;
    const auto& T = sim.particles[this->temperature_];
    const double step = latentBandFactor_ * curve.dT;
    double limit = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < T.size() && a < heatingRate_.size(); ++a) {
        const double rate = heatingRate_[a];
        if (!(rate > 0)) continue;
        const double outside = std::max(0.0, std::abs(T[a] - curve.Tm) - curve.dT);
        const double reach = std::max(step, rate * maxGrowth_ * lastDeltaT_);
        if (outside <= reach) limit = std::min(limit, step / rate);
    }
    return {limit, "latentBand"};
}

// Heat conduction's own update on the effective capacity C (paper eq. 13).
template <int Dim>
void EffectiveCapacity<Dim>::updateTemperature(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt)
{
    lastDeltaT_ = dt;
    LatentHeatModel<Dim>::updateTemperature(sim, heat, dt);
}

template <int Dim>
void EffectiveCapacity<Dim>::phase(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    Stopwatch watch;
    updateStateFields(sim);
    updateHeatingRate(sim, heat);
    this->seconds_ += watch.seconds();
}

template <int Dim>
void EffectiveCapacity<Dim>::describeModel(std::ostream& o) const
{
    o << "    band kernel        1D Wendland C2 on [-dT, dT], "
      << (this->options_.latentSpreading == LatentSpreading::kernel ? "spread by W, Shepard-normalised (paper eq. 14-15)"
                                                                    : "the particle's own temperature (paper eq. 15)")
      << '\n';
    o << "    latentBand dt      " << formatNumber(latentBandFactor_) << " dT per step at the current heating rate\n";
}

template class EffectiveCapacity<2>;
template class EffectiveCapacity<3>;

}  // namespace spherule
