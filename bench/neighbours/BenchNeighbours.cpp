// Neighbour-list build time against N (2D and 3D, jittered lattice, quintic h = dx):
// prints a table and the log-log slope of time against N, and writes a CSV.
//   bench_neighbours [out.csv] [--order lattice|cell|shuffled]
// The particles are put in cell order first (CellList::cellOrder, as ParticleSet::reorder does in
// the solver); `lattice` keeps the row-major generation order and `shuffled` a random one (as
// after long advection without reordering), to show what the reordering buys.
// Times are wall-clock medians of rebuilds on reused storage; the process CPU time is printed
// too because it is less sensitive to other load on a shared machine.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "neighbours/NeighbourList.hpp"

namespace spherule {
namespace {

double processSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

enum class Order { lattice, cell, shuffled };

struct Result {
    int dim = 0;
    std::size_t particles = 0;
    double firstSeconds = 0;   // includes allocating the pair storage
    double medianSeconds = 0;  // rebuild on reused storage
    double medianCpuSeconds = 0;
    std::size_t pairs = 0;
    double bytesPerParticle = 0;
};

template <int Dim>
Result run(std::size_t target, int repeats, Order order) {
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
    if (order == Order::shuffled) std::shuffle(x.begin(), x.end(), gen);

    DomainBox<Dim> box;
    box.max = Vec<Dim>::Constant(perAxis * dx);
    const Kernel<Dim> kernel(KernelType::quintic, dx);
    const double eta2 = 1e-4 * dx * dx;
    if (order == Order::cell) {
        CellList<Dim> cells;
        cells.build(x, kernel.support(), box);
        const std::vector<Index> newToOld = cells.cellOrder();
        std::vector<Vec<Dim>> reordered(n);
        for (std::size_t i = 0; i < n; ++i) reordered[i] = x[newToOld[i]];
        x.swap(reordered);
    }
    NeighbourList<Dim> list;
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    list.build(x, kernel, box, eta2);
    Result result;
    result.firstSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::vector<double> times, cpuTimes;
    for (int k = 0; k < repeats; ++k) {
        t0 = Clock::now();
        const double c0 = processSeconds();
        list.build(x, kernel, box, eta2);
        cpuTimes.push_back(processSeconds() - c0);
        times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    std::sort(cpuTimes.begin(), cpuTimes.end());
    result.medianCpuSeconds = cpuTimes[cpuTimes.size() / 2];
    result.dim = Dim;
    result.particles = n;
    result.medianSeconds = times[times.size() / 2];
    result.pairs = list.pairs();
    result.bytesPerParticle = static_cast<double>(list.memoryBytes()) / static_cast<double>(n);
    return result;
}

// Least-squares slope of log(seconds) against log(N).
double logLogSlope(const std::vector<Result>& results, int dim, double Result::*seconds) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int count = 0;
    for (const Result& r : results) {
        if (r.dim != dim) continue;
        const double lx = std::log(static_cast<double>(r.particles)), ly = std::log(r.*seconds);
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
    Order order = Order::cell;
    std::string orderName = "cell";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--order" && i + 1 < argc) {
            orderName = argv[++i];
            if (orderName == "cell") order = Order::cell;
            else if (orderName == "lattice") order = Order::lattice;
            else if (orderName == "shuffled") order = Order::shuffled;
            else {
                std::fprintf(stderr, "unknown order '%s' (cell, lattice or shuffled)\n", orderName.c_str());
                return 1;
            }
        } else {
            csvPath = arg;
        }
    }
    const int threads = omp_get_max_threads();
    std::printf("neighbour-list build, quintic h = dx, jittered lattice (+-5%% dx), %d thread(s), %s order\n", threads,
                orderName.c_str());
    std::printf("%10s %4s %12s %12s %12s %12s %8s %10s\n", "N", "dim", "seconds", "cpu [s]", "first [s]", "pairs",
                "pairs/N", "bytes/N");
    std::vector<Result> results;
    const auto report = [&](const Result& r) {
        results.push_back(r);
        std::printf("%10zu %4d %12.5f %12.5f %12.5f %12zu %8.2f %10.1f\n", r.particles, r.dim, r.medianSeconds,
                    r.medianCpuSeconds, r.firstSeconds, r.pairs,
                    static_cast<double>(r.pairs) / static_cast<double>(r.particles), r.bytesPerParticle);
        std::fflush(stdout);
    };
    report(run<2>(10000, 9, order));
    report(run<2>(100000, 5, order));
    report(run<2>(1000000, 3, order));
    report(run<3>(10000, 9, order));
    report(run<3>(100000, 5, order));
    report(run<3>(1000000, 3, order));
    const double wall2 = logLogSlope(results, 2, &Result::medianSeconds);
    const double wall3 = logLogSlope(results, 3, &Result::medianSeconds);
    const double cpu2 = logLogSlope(results, 2, &Result::medianCpuSeconds);
    const double cpu3 = logLogSlope(results, 3, &Result::medianCpuSeconds);
    std::printf("log-log slope of time against N: 2D %.3f, 3D %.3f (cpu time: 2D %.3f, 3D %.3f)\n", wall2, wall3, cpu2,
                cpu3);

    std::ofstream csv(csvPath);
    csv << "N,dim,threads,order,seconds,cpuSeconds,firstSeconds,pairs,bytesPerParticle\n";
    for (const Result& r : results)
        csv << r.particles << ',' << r.dim << ',' << threads << ',' << orderName << ',' << r.medianSeconds << ','
            << r.medianCpuSeconds << ',' << r.firstSeconds << ',' << r.pairs << ',' << r.bytesPerParticle << '\n';
    csv << "# slope 2D," << wall2 << ",3D," << wall3 << ",cpu 2D," << cpu2 << ",cpu 3D," << cpu3 << '\n';
    if (!csv) {
        std::fprintf(stderr, "cannot write %s\n", csvPath.c_str());
        return 1;
    }
    std::printf("wrote %s\n", csvPath.c_str());
    return 0;
}
