#pragma once
// The state on disk: <time>/particles.vtu (the restart file ParaView opens) and the
// <case>.pvd collection, both written to a temporary name and renamed.
#include <filesystem>
#include <string>

#include "io/VtkIO.hpp"
#include "physics/Simulation.hpp"

namespace spherule {

struct TimeState {
    double time = 0;
    long long timeIndex = 0;
    double deltaT = 0;
    double deltaT0 = 0;
};

// Writes caseDir/<timeName>/particles.vtu with field data time, timeIndex, deltaT, deltaT0,
// spacing and dimension, then adds it to the series and rewrites the .pvd.
template <int Dim>
void writeState(const Simulation<Dim>& sim, const std::string& timeName, const TimeState& state,
                PvdSeries& series, bool binary);

// A particle file read to start or restart a run, checked by checkParticleFile.
struct ParticleFile {
    std::string name;  // <timeName>/particles.vtu: how errors name it
    PointTable table;
    TimeState state;
    double spacing = 0;  // field data `spacing`: the dx it was generated with
};

// The one validation of a particle file on read (CASES.md "Output"): at least one particle;
// points and the point arrays id, m, rho, h present; every real value finite; m, rho, h > 0
// and T > 0 K where present; phase 0 (solid) or 1 (liquid); ids unique; field data time,
// timeIndex, deltaT, deltaT0 and spacing present and in range, `dimension` (where present)
// equal to `dimension`; the file's time equal to the time its directory `timeName` names (to
// the digits of the name); every particle inside the box of constant/domain when it has
// one (non-periodic axes, as FlowGuard's escape check). Throws Error(name, field, message).
// (Array sizes against NumberOfPoints are readVtu's check.)
void checkParticleFile(const PointTable& table, const std::string& name, const std::string& timeName, int dimension,
                       const DomainSettings& domain);

// Reads and checks caseDir/<timeName>/particles.vtu; nothing of the case is changed.
ParticleFile readParticleFile(const std::filesystem::path& caseDir, const std::string& timeName, int dimension,
                              const DomainSettings& domain);

// The file's particles into sim.particles (every field registered before the call must be
// present in the file; errors name the field).
template <int Dim>
void loadParticles(Simulation<Dim>& sim, const ParticleFile& file);

// <case>.pvd at the case root.
std::filesystem::path seriesFile(const std::filesystem::path& caseDir);

}  // namespace spherule
