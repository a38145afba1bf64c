#pragma once
// No phase change: the latent-heat strategy that has none. C is the constant capacity of
// each particle's phase (constant/thermophysicalProperties, SPEC.md section 2), and T follows
// paper eq. 13 on it.
#include "physics/heatConduction/LatentHeatModel.hpp"

namespace spherule {

template <int Dim>
class SensibleHeat : public LatentHeatModel<Dim> {
public:
    bool capacityVaries() const override { return false; }
    void initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
    // C_a = C of phase_a (solid or liquid).
    void capacity(Simulation<Dim>& sim, HeatConduction<Dim>& heat) override;
};

extern template class SensibleHeat<2>;
extern template class SensibleHeat<3>;

}  // namespace spherule
