#include "physics/phaseChange/PhaseChange.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Format.hpp"
#include "io/Dictionary.hpp"
#include "particles/FieldNames.hpp"
#include "physics/heatConduction/HeatConduction.hpp"
#include "physics/heatConduction/SensibleHeat.hpp"
#include "physics/phaseChange/EffectiveCapacity.hpp"
#include "physics/phaseChange/Enthalpy.hpp"

namespace spherule {

PhaseChangeOptions readPhaseChangeOptions(const ModelSwitch& phaseChange)
{
    PhaseChangeOptions o;
    if (!phaseChange.options) return o;
    const Dictionary& d = *phaseChange.options;
    d.checkKeywords({"model", "latentSpreading", "tolerance", "maxIter"});
    o.model = d.getChoiceOr("model", {"effectiveCapacity", "enthalpy"}, "effectiveCapacity") == "enthalpy"
                  ? PhaseChangeModel::enthalpy
                  : PhaseChangeModel::effectiveCapacity;
    o.latentSpreading = d.getChoiceOr("latentSpreading", {"none", "kernel"}, "none") == "kernel"
                            ? LatentSpreading::kernel
                            : LatentSpreading::none;
    if (o.model == PhaseChangeModel::enthalpy && d.found("latentSpreading"))
        throw d.error("latentSpreading", "applies to model effectiveCapacity only");
    o.tolerance = d.getScalarOr("tolerance", o.tolerance);
    if (!(o.tolerance > 0)) throw d.error("tolerance", "must be positive");
    o.maxIter = d.getIntOr("maxIter", o.maxIter);
    if (o.maxIter < 1) throw d.error("maxIter", "must be at least 1");
    return o;
}

template <int Dim>
std::unique_ptr<LatentHeatModel<Dim>> createLatentHeatModel(const Simulation<Dim>& sim,
                                                            const HeatTransferOptions& heatOptions,
                                                            const ThermalProperties& properties)
{
    if (!sim.physics.phaseChange.on) return std::make_unique<SensibleHeat<Dim>>();
    const PhaseChangeOptions options = readPhaseChangeOptions(sim.physics.phaseChange);
    if (options.model == PhaseChangeModel::enthalpy)
        return std::make_unique<Enthalpy<Dim>>(options, properties, heatOptions.scheme == HeatScheme::implicitEuler);
    return std::make_unique<EffectiveCapacity<Dim>>(sim, options, properties);
}

template <int Dim>
PhaseChange<Dim>::PhaseChange(const PhaseChangeOptions& options, const ThermalProperties& p)
    : options_(options), T0_(p.T0), where_(p.where)
{
    // Range checks of L and dT are made where they are read (ThermalProperties).
    for (auto [value, key] : {std::pair{&p.Tm, "Tm"}, std::pair{&p.L, "L"}, std::pair{&p.dT, "dT"}})
        if (!*value) throw Error(p.where, key, "missing required entry (phase change is on)");
    curve_.Tm = *p.Tm;
    curve_.L = *p.L;
    curve_.dT = *p.dT;
    curve_.Cs = p.solid.C;
    curve_.Cl = p.liquid.C;
}

template <int Dim>
void PhaseChange<Dim>::registerFields(Simulation<Dim>& sim)
{
    liquidFraction_ = sim.particles.addScalar(fieldName::liquidFraction);
    latentEnergy_ = sim.particles.addScalar(fieldName::latentEnergy);      // m L f (J)
    sensibleEnergy_ = sim.particles.addScalar(fieldName::sensibleEnergy);  // m H_sensible(T) (J)
}

template <int Dim>
void PhaseChange<Dim>::initialiseFields(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    temperature_ = heat.temperatureField();
    capacity_ = heat.capacityField();
    const auto& T = sim.particles[temperature_];
    if (T.empty()) return;
    const auto [lo, hi] = std::minmax_element(T.begin(), T.end());
    const double low = std::min(*lo, T0_), high = std::max(*hi, T0_);
    if (curve_.Tm < low || curve_.Tm > high)
        sim.log.warning(where_.str() + ": Tm: " + formatNumber(curve_.Tm) +
                        " K lies outside the range of the initial temperatures and T0 [" + formatNumber(low) + ", " +
                        formatNumber(high) + "] K: nothing will melt or freeze");
}

template <int Dim>
std::string PhaseChange<Dim>::timingSummary() const
{
    std::ostringstream o;
    o << "  phaseChange: " << formatNumber(seconds_, 4) << " s" << timingDetails() << '\n';
    return o.str();
}

template <int Dim>
void PhaseChange<Dim>::describe(Log& log) const
{
    std::ostringstream o;
    const bool enthalpy = options_.model == PhaseChangeModel::enthalpy;
    o << "  phaseChange          { model " << (enthalpy ? "enthalpy" : "effectiveCapacity");
    if (!enthalpy)
        o << "; latentSpreading " << (options_.latentSpreading == LatentSpreading::kernel ? "kernel" : "none");
    if (enthalpy) o << "; tolerance " << formatNumber(options_.tolerance) << "; maxIter " << options_.maxIter;
    o << "; }\n";
    o << "    melting band       [" << formatNumber(curve_.Tm - curve_.dT) << ", " << formatNumber(curve_.Tm + curve_.dT) << "] K (Tm "
      << formatNumber(curve_.Tm) << ", dT " << formatNumber(curve_.dT) << "), L " << formatNumber(curve_.L) << " J/kg, C_m " << formatNumber(curve_.Cm())
      << " J/(kg K)\n";
    describeModel(o);
    const double dTw = std::abs(T0_ - curve_.Tm);
    if (curve_.L > 0 && dTw > 0)
        o << "    Stefan number    = " << formatNumber(curve_.Cl * dTw / curve_.L, 5) << " (C_l |T0 - Tm| / L); dT/|T0 - Tm| = "
          << formatNumber(curve_.dT / dTw, 4) << '\n';
    log.stream() << o.str();
}

template class PhaseChange<2>;
template class PhaseChange<3>;
template std::unique_ptr<LatentHeatModel<2>> createLatentHeatModel(const Simulation<2>&, const HeatTransferOptions&,
                                                                   const ThermalProperties&);
template std::unique_ptr<LatentHeatModel<3>> createLatentHeatModel(const Simulation<3>&, const HeatTransferOptions&,
                                                                   const ThermalProperties&);

}  // namespace spherule
