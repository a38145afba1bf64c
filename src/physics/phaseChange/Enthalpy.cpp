#include "physics/phaseChange/Enthalpy.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/Format.hpp"
#include "physics/heatConduction/HeatConduction.hpp"

namespace spherule {

template <int Dim>
Enthalpy<Dim>::Enthalpy(const PhaseChangeOptions& options, const ThermalProperties& properties, bool implicitHeat)
    : PhaseChange<Dim>(options, properties), implicitHeat_(implicitHeat)
{
}

template <int Dim>
void Enthalpy<Dim>::initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    this->initialiseFields(sim, heat);
    const auto& T = sim.particles[this->temperature_];
    enthalpy_.resize(T.size());
    for (std::size_t a = 0; a < T.size(); ++a) enthalpy_[a] = this->curve_.enthalpy(T[a]);
    updateSensibleCapacity(sim);
    updateStateFields(sim);
}

template <int Dim>
void Enthalpy<Dim>::updateSensibleCapacity(Simulation<Dim>& sim)
{
    const auto& T = sim.particles[this->temperature_];
    auto& C = sim.particles[this->capacity_];
    for (std::size_t a = 0; a < T.size(); ++a) C[a] = this->curve_.sensibleCapacity(T[a]);
}

template <int Dim>
void Enthalpy<Dim>::updateStateFields(Simulation<Dim>& sim)
{
    const MeltingCurve& curve = this->curve_;
    PhaseChange<Dim>::updateStateFields(
        sim, [&curve](std::size_t, double T) { return curve.linearFraction(T); },
        [this, &curve](std::size_t a, double, double f) { return enthalpy_[a] - curve.L * f; });
}

template <int Dim>
void Enthalpy<Dim>::capacity(Simulation<Dim>& sim, HeatConduction<Dim>&)
{
    Stopwatch watch;
    iteratedThisStep_ = false;
    updateSensibleCapacity(sim);
    this->seconds_ += watch.seconds();
}

template <int Dim>
void Enthalpy<Dim>::updateTemperature(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt)
{
    Stopwatch watch;
    if (implicitHeat_)
        implicitStep(sim, heat, dt);
    else
        explicitStep(sim, heat, dt);
    this->seconds_ += watch.seconds();
}

// H^{n+1} = H^n + dt power(T^n)/rho, T^{n+1} = T(H^{n+1}) (SPEC.md section 4).
template <int Dim>
void Enthalpy<Dim>::explicitStep(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt)
{
    auto& T = sim.particles[this->temperature_];
    const auto& rho = sim.particles[sim.fields.density];
    heat.conductionPower(sim, T, dt, power_);
    for (std::size_t a = 0; a < T.size(); ++a) {
        enthalpy_[a] += dt * power_[a] / rho[a];
        T[a] = this->curve_.temperature(enthalpy_[a]);
    }
}

// Backward Euler in H: rho (H^{n+1} - H^n)/dt = power(T^{n+1}), T = T(H). Picard on the
// apparent-capacity linearisation about T^k = T(H^k):
//   rho C^k/dt (T - T^k) + rho (H^k - H^n)/dt = power(T),
// then H^{k+1} = H^n + dt power(T)/rho evaluated on the operator itself, so the energy
// balance holds to round-off at every iteration, whatever the linear-solver residual.
template <int Dim>
void Enthalpy<Dim>::implicitStep(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt)
{
    const MeltingCurve& curve = this->curve_;
    const PhaseChangeOptions& options = this->options_;
    auto& T = sim.particles[this->temperature_];
    const auto& rho = sim.particles[sim.fields.density];
    const std::size_t n = T.size();
    Hn_ = enthalpy_;
    Hk_ = enthalpy_;
    Tk_.assign(T.begin(), T.end());
    Capp_.resize(n);
    Tstart_.resize(n);
    const double scale = curve.L + 2 * curve.Cm() * curve.dT;
    int iterations = 0;
    double change = 0;
    for (;;) {
        ++iterations;
        for (std::size_t a = 0; a < n; ++a) {
            Capp_[a] = curve.apparentCapacity(Tk_[a]);
            Tstart_[a] = Tk_[a] - (Hk_[a] - Hn_[a]) / Capp_[a];
        }
        heat.solveBackwardEuler(sim, dt, Capp_, Tstart_, Tsolution_);
        heat.conductionPower(sim, Tsolution_, 0.0, power_);
        change = 0;
        for (std::size_t a = 0; a < n; ++a) {
            const double H = Hn_[a] + dt * power_[a] / rho[a];
            change = std::max(change, std::abs(H - Hk_[a]));
            Hk_[a] = H;
            Tk_[a] = curve.temperature(H);
        }
        if (change <= options.tolerance * scale || iterations >= options.maxIter) break;
    }
    if (change > options.tolerance * scale) {
        ++unconverged_;
        sim.log.warning("phaseChange: enthalpy iteration not converged in " + std::to_string(iterations) +
                        " iterations (max change " + formatNumber(change / scale, 3) + " of L + 2 C_m dT)");
    }
    // The surface heat of the last solution; H is the one that solution's power gives.
    heat.conductionPower(sim, Tsolution_, dt, power_);
    for (std::size_t a = 0; a < n; ++a) {
        enthalpy_[a] = Hn_[a] + dt * power_[a] / rho[a];
        T[a] = curve.temperature(enthalpy_[a]);
    }
    lastIterations_ = iterations;
    lastChange_ = change / scale;
    iteratedThisStep_ = true;
    ++picardSteps_;
    picardIterations_ += iterations;
}

template <int Dim>
void Enthalpy<Dim>::phase(Simulation<Dim>& sim, HeatConduction<Dim>&)
{
    Stopwatch watch;
    updateStateFields(sim);
    this->seconds_ += watch.seconds();
}

template <int Dim>
std::string Enthalpy<Dim>::progress() const
{
    if (!iteratedThisStep_) return {};
    std::ostringstream o;
    o << "H: " << lastIterations_ << " Picard it, change " << std::setprecision(3) << lastChange_;
    return o.str();
}

template <int Dim>
std::string Enthalpy<Dim>::timingDetails() const
{
    if (picardSteps_ == 0) return {};
    std::ostringstream o;
    o << " (" << picardSteps_ << " implicit enthalpy steps, "
      << formatNumber(static_cast<double>(picardIterations_) / static_cast<double>(picardSteps_), 4)
      << " Picard iterations each, " << unconverged_ << " not converged)";
    return o.str();
}

template <int Dim>
void Enthalpy<Dim>::describeModel(std::ostream& o) const
{
    const MeltingCurve& curve = this->curve_;
    o << "    latent release     linear over the band; apparent capacity C_m + L/(2 dT) = "
      << formatNumber(curve.Cm() + curve.L / (2 * curve.dT)) << " J/(kg K)\n";
    o << "    update             "
      << (implicitHeat_ ? "backward Euler in H, Picard on the apparent capacity"
                        : "forward Euler in H (heat dt limit from the sensible capacity)")
      << '\n';
}

template class Enthalpy<2>;
template class Enthalpy<3>;

}  // namespace spherule
