// spheruleParticles: system/particleDict -> 0/particles.vtu and the case's .pvd.
#include <iostream>

#include "ParticleGenerator.hpp"
#include "io/Arguments.hpp"
#include "io/CaseLock.hpp"
#include "physics/Modules.hpp"
#include "physics/StateIO.hpp"

using namespace spherule;

namespace {

template <int Dim>
void run(const std::filesystem::path& caseDir, const PhysicsProperties& physics)
{
    const SphSchemes schemes = readSphSchemes(caseDir);
    const PhaseDensities rho = readDensities(caseDir);
    const DomainSettings domain = readDomain(caseDir);
    const Dictionary particleDict = readCaseDictionary(caseDir, "system/particleDict");
    const ParticleDictSettings settings = readParticleDictSettings(particleDict);

    Log log(std::cout);
    Simulation<Dim> sim(caseDir, physics, schemes, settings.spacing, log);
    sim.registerStandardFields();
    auto modules = createModules(sim);
    for (auto& m : modules) m->registerFields(sim);

    generateParticles(sim, particleDict, rho, domain);
    sim.domain = makeDomainBox<Dim>(domain, sim.particles.positions(), sim.kernel.support());
    // Store particles in cell order, so that neighbours sit close in memory (ids keep the
    // lattice order).
    CellList<Dim> cells;
    cells.build(sim.particles.positions(), sim.kernel.support(), sim.domain);
    sim.particles.reorder(cells.cellOrder());
    sim.updateNeighbours();

    // Nothing is written before every input has been read and checked.
    std::filesystem::remove(seriesFile(caseDir));
    PvdSeries series(seriesFile(caseDir));
    writeState(sim, "0", TimeState{}, series, true);
    std::cout << "Wrote " << sim.particles.size() << " particles (" << Dim << "D, spacing " << settings.spacing
              << ", " << sim.freeSurface.gatedCount() << " in the free-surface band) to 0/particles.vtu\n";
}

}  // namespace

int main(int argc, char** argv)
{
    Arguments args("spheruleParticles", "Generates the initial particles 0/particles.vtu from system/particleDict.");
    try {
        if (!args.parse(argc, argv)) return 0;
        const auto caseDir = args.caseDir();
        printBanner(args.application(), caseDir);
        const PhysicsProperties physics = readPhysicsProperties(caseDir);
        // It replaces 0/ and the .pvd: not while a solver runs on the case.
        const CaseLock lock(caseDir, args.application(), [](const std::string& line) { std::cout << line << '\n'; });
        if (physics.dimension == 2)
            run<2>(caseDir, physics);
        else
            run<3>(caseDir, physics);
    } catch (const Error& e) {
        std::cerr << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "spheruleParticles: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
