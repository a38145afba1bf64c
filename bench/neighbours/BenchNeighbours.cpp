// Neighbour-list build time against N (2D and 3D, jittered lattice, quintic h = dx):
// prints a table and the log-log slope of time against N, and writes a CSV.
//   bench_neighbours [out.csv] [--shuffle]
// --shuffle randomises the particle order (as after long advection without reordering),
// showing what ParticleSet::reorder by CellList::cellOrder buys.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "neighbours/NeighbourList.hpp"

namespace spherule {
namespace {

struct Result {
    int dim = 0;
    std::size_t particles = 0;
    double firstSeconds = 0;   // includes allocating the pair storage
    double medianSeconds = 0;  // rebuild on reused storage
    std::size_t pairs = 0;
    double bytesPerParticle = 0;
};

template <int Dim>
Result run(std::size_t target, int repeats, bool shuffle) {
    const double dx = 1.0;
    const int perAxis = static_cast<int>(std::lround(std::pow(static_cast<double>(target), 1.0 / Dim)));
    std::size_t n = 1;
    for (int d = 0; d < Dim; ++d) n *= static_cast<std::size_t>(perAxis);
    std::vector<Vec<Dim>> x(n);
    std::mt19937_64 gen(42);
    std::uniform_real_distribution<double> jitter(-0.05 * dx, 0.05 * dx);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t rest = i;
        for (int d = 0; d < Dim; ++d) {
            x[i][d] = (static_cast<double>(rest % perAxis) + 0.5) * dx + jitter(gen);
            rest /= perAxis;
        }
    }
    if (shuffle) std::shuffle(x.begin(), x.end(), gen);

    DomainBox<Dim> box;
    box.max = Vec<Dim>::Constant(perAxis * dx);
    const Kernel<Dim> kernel(KernelType::quintic, dx);
    const double eta2 = 1e-4 * dx * dx;
    NeighbourList<Dim> list;
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    list.build(x, kernel, box, eta2);
    Result result;
    result.firstSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::vector<double> times;
    for (int k = 0; k < repeats; ++k) {
        t0 = Clock::now();
        list.build(x, kernel, box, eta2);
        times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    result.dim = Dim;
    result.particles = n;
    result.medianSeconds = times[times.size() / 2];
    result.pairs = list.pairs();
    result.bytesPerParticle = static_cast<double>(list.memoryBytes()) / static_cast<double>(n);
    return result;
}

// Least-squares slope of log(seconds) against log(N).
double logLogSlope(const std::vector<Result>& results, int dim) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int count = 0;
    for (const Result& r : results) {
        if (r.dim != dim) continue;
        const double lx = std::log(static_cast<double>(r.particles)), ly = std::log(r.medianSeconds);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++count;
    }
    return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

}  // namespace
}  // namespace spherule

int main(int argc, char** argv) {
    using namespace spherule;
    std::string csvPath = "bench_neighbours.csv";
    bool shuffle = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--shuffle") shuffle = true;
        else csvPath = arg;
    }
    const int threads = omp_get_max_threads();
    std::printf("neighbour-list build, quintic h = dx, jittered lattice (+-5%% dx), %d thread(s)%s\n", threads,
                shuffle ? ", shuffled order" : "");
    std::printf("%10s %4s %12s %12s %12s %8s %10s\n", "N", "dim", "seconds", "first [s]", "pairs", "pairs/N",
                "bytes/N");
    std::vector<Result> results;
    const auto report = [&](const Result& r) {
        results.push_back(r);
        std::printf("%10zu %4d %12.5f %12.5f %12zu %8.2f %10.1f\n", r.particles, r.dim, r.medianSeconds, r.firstSeconds,
                    r.pairs, static_cast<double>(r.pairs) / static_cast<double>(r.particles), r.bytesPerParticle);
        std::fflush(stdout);
    };
    report(run<2>(10000, 9, shuffle));
    report(run<2>(100000, 5, shuffle));
    report(run<2>(1000000, 3, shuffle));
    report(run<3>(10000, 9, shuffle));
    report(run<3>(100000, 5, shuffle));
    report(run<3>(1000000, 2, shuffle));
    std::printf("log-log slope of time against N: 2D %.3f, 3D %.3f\n", logLogSlope(results, 2), logLogSlope(results, 3));

    std::ofstream csv(csvPath);
    csv << "N,dim,threads,seconds,firstSeconds,pairs,bytesPerParticle\n";
    for (const Result& r : results)
        csv << r.particles << ',' << r.dim << ',' << threads << ',' << r.medianSeconds << ',' << r.firstSeconds << ','
            << r.pairs << ',' << r.bytesPerParticle << '\n';
    csv << "# slope2D," << logLogSlope(results, 2) << "\n# slope3D," << logLogSlope(results, 3) << '\n';
    if (!csv) {
        std::fprintf(stderr, "cannot write %s\n", csvPath.c_str());
        return 1;
    }
    std::printf("wrote %s\n", csvPath.c_str());
    return 0;
}
