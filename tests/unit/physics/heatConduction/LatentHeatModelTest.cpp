// The latent heat of melting is a strategy of the heat-conduction module (SPEC.md section 4,
// LatentHeatModel.hpp): with phase change on or off the case has one heat module, which
// registers the phase-change state fields ahead of T, C, surfaceHeat (the output's field
// order) and sets C and the phase from the initial temperatures itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "io/Dictionary.hpp"
#include "physics/Modules.hpp"
#include "physics/heatConduction/HeatConduction.hpp"

namespace spherule {
namespace {

constexpr double Tm = 1000, L = 20, dT = 0.5, Cs = 1, Cl = 3;

// A case folder with constant/thermophysicalProperties of the melting-square tutorial's kind.
std::filesystem::path thermalCase()
{
    const auto dir = std::filesystem::temp_directory_path() / ("spheruleLatentHeat" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "constant");
    std::ofstream(dir / "constant/thermophysicalProperties")
        << "solid { k [1 1 -3 -1 0 0 0] 1; C [0 2 -2 -1 0 0 0] " << Cs << "; }\n"
        << "liquid { k [1 1 -3 -1 0 0 0] 1; C [0 2 -2 -1 0 0 0] " << Cl << "; }\n"
        << "Tm [0 0 0 1 0 0 0] " << Tm << ";\nL [0 2 -2 0 0 0 0] " << L << ";\ndT [0 0 0 1 0 0 0] " << dT
        << ";\nT0 [0 0 0 1 0 0 0] 1010;\n";
    return dir;
}

PhysicsProperties physics(bool phaseChange, const std::string& model = "")
{
    PhysicsProperties p;
    p.dimension = 2;
    p.heatTransfer.on = true;
    p.phaseChange.on = phaseChange;
    if (!model.empty()) p.phaseChange.options = Dictionary::parse("model " + model + ";", "physicsProperties");
    return p;
}

// 6 x 6 particles, the left half solid at Tm - 2 dT, the right half liquid at Tm + 2 dT.
struct Square {
    std::ostringstream text;
    Log log{text};
    Simulation<2> sim;
    std::vector<std::unique_ptr<PhysicsModule<2>>> modules;

    explicit Square(const PhysicsProperties& p) : sim(thermalCase(), p, SphSchemes{}, 1.0 / 6, log)
    {
        const int n = 6;
        const double dx = 1.0 / n;
        sim.domain.min = Vec<2>::Zero();
        sim.domain.max = Vec<2>::Ones();
        sim.registerStandardFields();
        modules = createModules(sim);
        for (auto& m : modules) m->registerFields(sim);
        sim.particles.resize(static_cast<std::size_t>(n) * n);
        const ScalarField T = *sim.particles.findScalar("T");
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                sim.particles.positions()[i * n + j] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
                sim.particles[T][i * n + j] = i < n / 2 ? Tm - 2 * dT : Tm + 2 * dT;
                sim.particles[sim.fields.phase][i * n + j] = i < n / 2 ? 0 : 1;
            }
        sim.particles[sim.fields.mass].assign(sim.particles.size(), dx * dx);
        sim.particles[sim.fields.density].assign(sim.particles.size(), 1.0);
        sim.updateNeighbours();
        for (auto& m : modules) m->initialise(sim);
    }

    ~Square() { std::filesystem::remove_all(sim.caseDir); }

    const std::vector<double>& scalar(const std::string& name) { return sim.particles[*sim.particles.findScalar(name)]; }

    std::vector<std::string> writtenFields() const
    {
        std::vector<std::string> names;
        for (const auto& a : sim.particles.toTable().arrays) names.push_back(a.name);
        return names;
    }
};

std::vector<std::string> subsequence(const std::vector<std::string>& all, const std::vector<std::string>& wanted)
{
    std::vector<std::string> found;
    for (const auto& name : all)
        if (std::find(wanted.begin(), wanted.end(), name) != wanted.end()) found.push_back(name);
    return found;
}

TEST(LatentHeatModel, SensibleHeatSetsThePhaseCapacity)
{
    Square square(physics(false));
    ASSERT_EQ(square.modules.size(), 1u);
    EXPECT_EQ(square.modules[0]->name(), "heatConduction");
    const auto& C = square.scalar("C");
    const auto& phase = square.sim.particles[square.sim.fields.phase];
    for (std::size_t a = 0; a < C.size(); ++a) EXPECT_EQ(C[a], phase[a] == 1 ? Cl : Cs);
    // C is constant: not written; no phase-change fields.
    EXPECT_EQ(subsequence(square.writtenFields(), {"liquidFraction", "T", "C", "surfaceHeat"}),
              (std::vector<std::string>{"T", "surfaceHeat"}));
}

TEST(LatentHeatModel, PhaseChangeIsHeldByHeatConduction)
{
    for (const std::string model : {"effectiveCapacity", "enthalpy"}) {
        SCOPED_TRACE(model);
        Square square(physics(true, model));
        ASSERT_EQ(square.modules.size(), 1u);
        EXPECT_EQ(square.modules[0]->name(), "heatConduction");
        EXPECT_EQ(subsequence(square.writtenFields(),
                              {"liquidFraction", "latentEnergy", "sensibleEnergy", "T", "C", "surfaceHeat"}),
                  (std::vector<std::string>{"liquidFraction", "latentEnergy", "sensibleEnergy", "T", "C", "surfaceHeat"}));
        // Outside the band: the phase follows T, and C is the sensible capacity of that side.
        const auto& T = square.scalar("T");
        const auto& C = square.scalar("C");
        const auto& f = square.scalar("liquidFraction");
        const auto& phase = square.sim.particles[square.sim.fields.phase];
        for (std::size_t a = 0; a < T.size(); ++a) {
            const bool liquid = T[a] > Tm;
            EXPECT_EQ(phase[a], liquid ? 1 : 0);
            EXPECT_EQ(f[a], liquid ? 1.0 : 0.0);
            EXPECT_EQ(C[a], liquid ? Cl : Cs);
        }
    }
}

}  // namespace
}  // namespace spherule
