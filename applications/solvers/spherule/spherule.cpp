// spherule: the ISPH solver for melting, heat transfer and capillary rounding.
#include <iostream>

#include "SolverLoop.hpp"
#include "io/Arguments.hpp"
#include "io/CaseLock.hpp"

using namespace spherule;

int main(int argc, char** argv)
{
    Arguments args("spherule", "Runs the case: heat conduction, phase change, free-surface flow and surface "
                               "tension as constant/physicsProperties switches them on.");
    try {
        if (!args.parse(argc, argv)) return 0;
        const auto caseDir = args.caseDir();
        printBanner(args.application(), caseDir);
        Log log(std::cout);
        const PhysicsProperties physics = readPhysicsProperties(caseDir);
        // Held until main returns or the error unwinds it (a SIGINT/SIGTERM stop returns).
        const CaseLock lock(caseDir, args.application(), [&](const std::string& line) { log.info(line); });
        if (physics.dimension == 2) {
            SolverLoop<2> loop(caseDir, physics, log);
            return loop.run();
        }
        SolverLoop<3> loop(caseDir, physics, log);
        return loop.run();
    } catch (const Error& e) {
        std::cout.flush();
        std::cerr << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "spherule: " << e.what() << '\n';
        return 1;
    }
}
