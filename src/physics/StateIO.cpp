#include "physics/StateIO.hpp"

namespace spherule {

std::filesystem::path seriesFile(const std::filesystem::path& caseDir)
{
    auto dir = std::filesystem::absolute(caseDir).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    return dir / (dir.filename().string() + ".pvd");
}

template <int Dim>
void writeState(const Simulation<Dim>& sim, const std::string& timeName, const TimeState& state,
                PvdSeries& series, bool binary)
{
    PointTable table = sim.particles.toTable();
    table.fieldData = {{"time", state.time},
                       {"timeIndex", static_cast<double>(state.timeIndex)},
                       {"deltaT", state.deltaT},
                       {"deltaT0", state.deltaT0},
                       {"spacing", sim.dx},
                       {"dimension", static_cast<double>(Dim)}};
    const std::string relative = timeName + "/particles.vtu";
    writeVtu(table, sim.caseDir / relative, binary);
    series.add(state.time, relative);
    series.write();
}

namespace {
const PointTable readTable(const std::filesystem::path& caseDir, const std::string& timeName)
{
    return readVtu(caseDir / timeName / "particles.vtu");
}

double fieldDataOr(const PointTable& t, const char* name, double fallback)
{
    const double* v = t.findFieldData(name);
    return v ? *v : fallback;
}
}  // namespace

template <int Dim>
TimeState readState(Simulation<Dim>& sim, const std::string& timeName)
{
    const std::string relative = timeName + "/particles.vtu";
    const PointTable table = readTable(sim.caseDir, timeName);
    const double dimension = fieldDataOr(table, "dimension", Dim);
    if (dimension != Dim)
        throw Error(SourceLocation{relative, 0, 0}, "dimension",
                    "the particle file is " + std::to_string(static_cast<int>(dimension)) +
                        "D but constant/physicsProperties says dimension " + std::to_string(Dim));
    sim.particles.fromTable(table, relative);
    TimeState s;
    s.time = fieldDataOr(table, "time", 0);
    s.timeIndex = static_cast<long long>(fieldDataOr(table, "timeIndex", 0));
    s.deltaT = fieldDataOr(table, "deltaT", 0);
    s.deltaT0 = fieldDataOr(table, "deltaT0", 0);
    return s;
}

double readSpacing(const std::filesystem::path& caseDir, const std::string& timeName)
{
    const PointTable table = readTable(caseDir, timeName);
    const double* dx = table.findFieldData("spacing");
    if (!dx || !(*dx > 0))
        throw Error(SourceLocation{timeName + "/particles.vtu", 0, 0}, "spacing",
                    "no particle spacing in the file's field data (was it written by spheruleParticles?)");
    return *dx;
}

template void writeState(const Simulation<2>&, const std::string&, const TimeState&, PvdSeries&, bool);
template void writeState(const Simulation<3>&, const std::string&, const TimeState&, PvdSeries&, bool);
template TimeState readState(Simulation<2>&, const std::string&);
template TimeState readState(Simulation<3>&, const std::string&);

}  // namespace spherule
