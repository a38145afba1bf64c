#include "physics/Modules.hpp"

#include "physics/flow/FlowModule.hpp"
#include "physics/heatConduction/HeatConduction.hpp"
#include "physics/surfaceTension/SurfaceTension.hpp"

namespace spherule {

template <int Dim>
std::vector<std::unique_ptr<PhysicsModule<Dim>>> createModules(const Simulation<Dim>& sim)
{
    std::vector<std::unique_ptr<PhysicsModule<Dim>>> modules;
    const PhysicsProperties& p = sim.physics;
    if (p.phaseChange.on && !p.heatTransfer.on) throw Error(p.where, "phaseChange", "phase change needs heatTransfer on");
    // Phase change is the latent-heat strategy of heat conduction (LatentHeatModel), not a module.
    if (p.heatTransfer.on) modules.push_back(std::make_unique<HeatConduction<Dim>>(sim));
    if (p.flow.on) modules.push_back(std::make_unique<FlowModule<Dim>>(sim));  // gravity included
    // After flow: surface tension adds to the U that flow owns (forces hook, SPEC.md 8).
    if (p.surfaceTension.on) {
        if (!p.flow.on) throw Error(p.where, "surfaceTension", "surface tension needs flow on");
        modules.push_back(std::make_unique<SurfaceTension<Dim>>(sim));
    }
    if (p.gravity.on && !p.flow.on) throw Error(p.where, "gravity", "gravity needs flow on");
    return modules;
}

template std::vector<std::unique_ptr<PhysicsModule<2>>> createModules(const Simulation<2>&);
template std::vector<std::unique_ptr<PhysicsModule<3>>> createModules(const Simulation<3>&);

}  // namespace spherule
