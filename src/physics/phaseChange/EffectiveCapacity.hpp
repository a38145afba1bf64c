#pragma once
// The effective-capacity model of latent heat (paper eq. 14-15, SPEC.md section 4): heat
// conduction's update on C = C_sensible + L_a, L_a = L sum_b V_b W_T(T_b - Tm) W_ab, with the
// latentBand time-step limit so that no step jumps the band.
#include <vector>

#include "physics/phaseChange/PhaseChange.hpp"

namespace spherule {

template <int Dim>
class EffectiveCapacity : public PhaseChange<Dim> {
public:
    EffectiveCapacity(const Simulation<Dim>& sim, const PhaseChangeOptions& options,
                      const ThermalProperties& properties);

    void initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
    void capacity(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
    TimeStepLimit maxDeltaT(const Simulation<Dim>& sim) const override;
    void updateTemperature(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt) override;
    void phase(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;

private:
    // C = C_sensible + L_a in the band (paper eq. 14-15).
    void updateEffectiveCapacity(Simulation<Dim>& sim);
    // The current heating rate |dT/dt| per particle, for the latentBand limit.
    void updateHeatingRate(Simulation<Dim>& sim, HeatConduction<Dim>& heat);
    // liquidFraction from the band kernel's integral, sensibleEnergy from the sensible curve.
    void updateStateFields(Simulation<Dim>& sim);
    void describeModel(std::ostream& o) const override;

    double latentBandFactor_ = 0.5;
    double maxGrowth_ = 1.2;
    bool particlesMove_ = false;

    std::vector<double> heatingRate_, power_, bandWeight_;
    bool rateKnown_ = false;
    double lastDeltaT_ = 0;
};

extern template class EffectiveCapacity<2>;
extern template class EffectiveCapacity<3>;

}  // namespace spherule
