#pragma once
// Latent heat of melting (SPEC.md section 4): the effective-capacity model of the paper
// (eq. 14-15) or the enthalpy model, on top of the heat-conduction module. Registered before
// heat conduction so that its preStep (capacity) runs first and its phase hook after heat.
#include <string>
#include <vector>

#include "physics/PhysicsModule.hpp"
#include "physics/heatConduction/HeatConduction.hpp"
#include "physics/phaseChange/MeltingCurve.hpp"

namespace spherule {

enum class PhaseChangeModel { effectiveCapacity, enthalpy };
// Where the effective-capacity model takes the band weight W_T from: the particle's own
// temperature (none), or the kernel-smoothed band weights of its neighbours (kernel, paper
// eq. 14). SPEC.md section 4 gives the measurements behind the default.
enum class LatentSpreading { none, kernel };

// `phaseChange on;` or
// `phaseChange { model effectiveCapacity|enthalpy; latentSpreading none|kernel; tolerance; maxIter; }`
// (tolerance and maxIter: the Picard iteration of the implicit enthalpy step).
struct PhaseChangeOptions {
    PhaseChangeModel model = PhaseChangeModel::effectiveCapacity;
    LatentSpreading latentSpreading = LatentSpreading::none;
    double tolerance = 1e-10;  // on max |H^{k+1} - H^k| relative to L + 2 C_m dT
    long long maxIter = 100;
};

PhaseChangeOptions readPhaseChangeOptions(const ModelSwitch& phaseChange);
const SettingsTable<PhaseChangeOptions>& phaseChangeOptionsTable();

template <int Dim>
class PhaseChange : public PhysicsModule<Dim> {
public:
    // `heat` is the case's heat-conduction module (phase change needs heat transfer on).
    PhaseChange(const Simulation<Dim>& sim, HeatConduction<Dim>& heat);

    std::string name() const override { return "phaseChange"; }
    void registerFields(Simulation<Dim>& sim) override;
    void initialise(Simulation<Dim>& sim) override;
    void describe(Log& log) const override;
    void preStep(Simulation<Dim>& sim) override;
    TimeStepLimit maxDeltaT(const Simulation<Dim>& sim) const override;
    void heat(Simulation<Dim>& sim, double dt) override;
    void phase(Simulation<Dim>& sim) override;
    std::string progress() const override;
    std::string timingSummary() const override;

    const MeltingCurve& curve() const { return curve_; }

private:
    // C = C_m + L_a in the band, L_a = L sum_b V_b W_T(T_b - Tm) W_ab (paper eq. 14-15).
    void updateEffectiveCapacity(Simulation<Dim>& sim);
    // The current heating rate |dT/dt| per particle, for the latentBand limit.
    void updateHeatingRate(Simulation<Dim>& sim);
    // phase flips where T crosses Tm; liquidFraction, latentEnergy, sensibleEnergy from T.
    void updateStateFields(Simulation<Dim>& sim);
    void explicitEnthalpyStep(Simulation<Dim>& sim, double dt);
    void implicitEnthalpyStep(Simulation<Dim>& sim, double dt);

    PhaseChangeOptions options_;
    HeatConduction<Dim>& heat_;
    MeltingCurve curve_;
    double latentBandFactor_ = 0.5;
    double maxGrowth_ = 1.2;
    bool implicitHeat_ = false;
    bool particlesMove_ = false;

    ScalarField temperature_, capacity_, liquidFraction_, latentEnergy_, sensibleEnergy_;

    std::vector<double> enthalpy_;  // H per unit mass (enthalpy model)
    std::vector<double> heatingRate_, power_, bandWeight_;
    std::vector<double> Hn_, Hk_, Tk_, Capp_, Tstart_, Tsolution_;
    bool rateKnown_ = false;
    double lastDeltaT_ = 0;

    int lastIterations_ = 0;
    double lastChange_ = 0;
    bool iteratedThisStep_ = false;
    long long picardSteps_ = 0, picardIterations_ = 0, unconverged_ = 0;
    double seconds_ = 0;
};

extern template class PhaseChange<2>;
extern template class PhaseChange<3>;

}  // namespace spherule
