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

// Reads caseDir/<timeName>/particles.vtu into sim.particles (fields registered before the
// call must be present). Returns the time state stored in it.
template <int Dim>
TimeState readState(Simulation<Dim>& sim, const std::string& timeName);

// The particle spacing a particle file was generated with (field data `spacing`).
double readSpacing(const std::filesystem::path& caseDir, const std::string& timeName);

// <case>.pvd at the case root.
std::filesystem::path seriesFile(const std::filesystem::path& caseDir);

}  // namespace spherule
