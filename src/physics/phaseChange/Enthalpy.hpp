#pragma once
// The enthalpy model of latent heat (SPEC.md section 4): H per unit mass is the state,
// T = T(H) on the melting curve, latent heat released linearly over the band. It takes over
// heat conduction's temperature update: forward Euler in H, or backward Euler in H by Picard
// iteration on the apparent capacity. C is the sensible capacity (the smallest dH/dT), which
// the explicit stability bound of the operator uses.
#include <string>
#include <vector>

#include "physics/phaseChange/PhaseChange.hpp"

namespace spherule {

template <int Dim>
class Enthalpy : public PhaseChange<Dim> {
public:
    // `implicitHeat`: heat conduction's scheme is implicit (backward Euler in H).
    Enthalpy(const PhaseChangeOptions& options, const ThermalProperties& properties, bool implicitHeat);

    void initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
    void capacity(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
    void updateTemperature(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt) override;
    void phase(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
    std::string progress() const override;

private:
    // C = C_sensible(T): the heat operator's stability bound uses the smallest dH/dT.
    void updateSensibleCapacity(Simulation<Dim>& sim);
    void explicitStep(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt);
    void implicitStep(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt);
    // liquidFraction linear over the band, sensibleEnergy = m (H - L f).
    void updateStateFields(Simulation<Dim>& sim);
    void describeModel(std::ostream& o) const override;
    std::string timingDetails() const override;

    bool implicitHeat_ = false;

    std::vector<double> enthalpy_;  // H per unit mass
    std::vector<double> power_;
    std::vector<double> Hn_, Hk_, Tk_, Capp_, Tstart_, Tsolution_;

    int lastIterations_ = 0;
    double lastChange_ = 0;
    bool iteratedThisStep_ = false;
    long long picardSteps_ = 0, picardIterations_ = 0, unconverged_ = 0;
};

extern template class Enthalpy<2>;
extern template class Enthalpy<3>;

}  // namespace spherule
