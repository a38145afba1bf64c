#include "physics/heatConduction/LatentHeatModel.hpp"

#include "physics/heatConduction/HeatConduction.hpp"

namespace spherule {

template <int Dim>
void LatentHeatModel<Dim>::updateTemperature(Simulation<Dim>& sim, HeatConduction<Dim>& heat, double dt)
{
    heat.conductionStep(sim, dt);
}

template class LatentHeatModel<2>;
template class LatentHeatModel<3>;

}  // namespace spherule
