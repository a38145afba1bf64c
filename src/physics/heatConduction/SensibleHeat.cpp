#include "physics/heatConduction/SensibleHeat.hpp"

#include "physics/heatConduction/HeatConduction.hpp"

namespace spherule {

template <int Dim>
void SensibleHeat<Dim>::initialise(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    capacity(sim, heat);
}

template <int Dim>
void SensibleHeat<Dim>::capacity(Simulation<Dim>& sim, HeatConduction<Dim>& heat)
{
    const auto& phase = sim.particles[sim.fields.phase];
    auto& C = sim.particles[heat.capacityField()];
    const ThermalProperties& properties = heat.properties();
    for (std::size_t a = 0; a < C.size(); ++a) C[a] = properties.phase(phase[a]).C;
}

template class SensibleHeat<2>;
template class SensibleHeat<3>;

}  // namespace spherule
