#pragma once
// system/particleDict -> initial particles (CASES.md "system/particleDict"): regions on a
// lattice of cell centres, later regions overriding earlier ones, initial fields as
// constants or muparser expressions in x y z.
#include <filesystem>

#include "physics/Simulation.hpp"

namespace spherule {

struct ParticleDictSettings {
    double spacing = 0;
    std::string lattice = "cubic";
    double jitter = 0;
    long long jitterSeed = 1;
};

// Fills sim.particles (positions, ids, standard fields, T/U/p where the active models use
// them) from the case's system/particleDict; returns the settings read.
template <int Dim>
void generateParticles(Simulation<Dim>& sim, const Dictionary& particleDict, const PhaseDensities& rho,
                       const DomainSettings& domain);

// Reads `spacing`, `lattice`, `jitter`, `jitterSeed` with their checks.
ParticleDictSettings readParticleDictSettings(const Dictionary& particleDict);

}  // namespace spherule
