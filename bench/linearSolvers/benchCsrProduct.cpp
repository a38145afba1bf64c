// CSR sparse matrix-vector product rate: the machine's memory-bandwidth yardstick for the 3D
// step cost (issue #18 "Must show": step cost per particle-neighbour pair at most 100 times the
// CSR product cost per nonzero, both measured in the same run; bench/flow/stepCost3d.py runs
// this beside the solver and prints the ratio).
//
// The matrix is an Eigen row-major SparseMatrix<double, RowMajor, int> with an SPH-like
// pattern: rows are the nodes of a periodic cubic lattice numbered row-major (the locality of
// cell-ordered particles), and row i holds the `nonzeros` lattice nodes nearest to node i
// (itself included, ties broken by offset), so every row has exactly that many nonzeros and the
// columns of a row spread over the planes of a sphere, as a kernel support does. Values and
// x are pseudo-random (fixed seed). The default 1e5 rows make the matrix (12 bytes a
// nonzero) far larger than the caches, so the product streams from memory.
//
// Timing: blocks of products y = A x, each block at least --seconds of CPU time; the median
// block rate is reported. CPU time is CLOCK_PROCESS_CPUTIME_ID (summed over threads: the rate
// per core), the steady measure on a shared machine; wall time is reported beside it. Run
// with OMP_NUM_THREADS=1 (Eigen parallelises row-major products with OpenMP otherwise).
//
// Usage: bench_csrProduct [--rows N] [--nonzeros K[,K...]] [--seconds S] [--blocks B] [--csv FILE]
//   defaults: --rows 100000 --nonzeros 100,600 --seconds 0.3 --blocks 5
// Prints one line per K and, with --csv, one CSV row per K:
//   rows,nonzeros_per_row,nonzeros,matrix_MB,threads,products,cpu_ns_per_nonzero,
//   nonzeros_per_cpu_s,nonzeros_per_wall_s
// Never fails on speed: it measures.
#include <omp.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The `count` lattice offsets nearest to the origin (the origin first), ties broken by the
// offset's components so that the pattern is deterministic.
std::vector<std::array<int, 3>> nearestOffsets(int count) {
    int radius = 1;
    while ((2 * radius + 1) * (2 * radius + 1) * (2 * radius + 1) < 4 * count) ++radius;
    std::vector<std::array<int, 3>> offsets;
    for (int i = -radius; i <= radius; ++i)
        for (int j = -radius; j <= radius; ++j)
            for (int k = -radius; k <= radius; ++k) offsets.push_back({i, j, k});
    auto norm2 = [](const std::array<int, 3>& o) { return o[0] * o[0] + o[1] * o[1] + o[2] * o[2]; };
    std::stable_sort(offsets.begin(), offsets.end(), [&](const auto& a, const auto& b) {
        return norm2(a) != norm2(b) ? norm2(a) < norm2(b) : a < b;
    });
    offsets.resize(static_cast<std::size_t>(count));
    return offsets;
}

// Periodic lattice of side n (n^3 rows), `perRow` nonzeros in every row. perRow <= n^3.
RowMajorMatrix sphLikeMatrix(int n, int perRow, std::mt19937_64& random) {
    const std::vector<std::array<int, 3>> offsets = nearestOffsets(perRow);
    const long rows = static_cast<long>(n) * n * n;
    const long nonzeros = rows * perRow;
    RowMajorMatrix A(rows, rows);
    A.resizeNonZeros(nonzeros);  // compressed storage, filled in place below
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    double* value = A.valuePtr();
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<int> columns(static_cast<std::size_t>(perRow));
    auto wrap = [n](int i) { return ((i % n) + n) % n; };
    long at = 0;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const long row = (static_cast<long>(z) * n + y) * n + x;
                outer[row] = static_cast<int>(at);
                for (int c = 0; c < perRow; ++c) {
                    const auto& o = offsets[static_cast<std::size_t>(c)];
                    columns[static_cast<std::size_t>(c)] =
                        (wrap(z + o[2]) * n + wrap(y + o[1])) * n + wrap(x + o[0]);
                }
                std::sort(columns.begin(), columns.end());
                for (int c = 0; c < perRow; ++c, ++at) {
                    inner[at] = columns[static_cast<std::size_t>(c)];
                    value[at] = uniform(random);
                }
            }
    outer[rows] = static_cast<int>(at);
    return A;
}

struct Result {
    long rows = 0;
    int perRow = 0;
    long nonzeros = 0;
    double matrixMB = 0;
    int threads = 1;
    long products = 0;
    double cpuNsPerNonzero = 0;
    double nonzerosPerCpuSecond = 0;
    double nonzerosPerWallSecond = 0;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

Result measure(long targetRows, int perRow, double blockSeconds, int blocks) {
    int n = std::max(2, static_cast<int>(std::lround(std::cbrt(static_cast<double>(targetRows)))));
    while (static_cast<long>(n) * n * n < perRow) ++n;
    std::mt19937_64 random(20240518u + static_cast<unsigned>(perRow));
    const RowMajorMatrix A = sphLikeMatrix(n, perRow, random);
    Eigen::VectorXd x(A.cols());
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = uniform(random);
    Eigen::VectorXd y(A.rows());
    y.noalias() = A * x;  // warm-up: pages touched, caches in their streaming state

    std::vector<double> cpuRates, wallRates;
    long products = 0;
    double checksum = 0;
    for (int b = 0; b < blocks; ++b) {
        const double cpu0 = processCpuSeconds(), wall0 = wallSeconds();
        long count = 0;
        double cpu = 0;
        do {
            y.noalias() = A * x;
            checksum += y[count % y.size()];
            ++count;
            cpu = processCpuSeconds() - cpu0;
        } while (cpu < blockSeconds);
        const double wall = wallSeconds() - wall0;
        const double done = static_cast<double>(count) * static_cast<double>(A.nonZeros());
        cpuRates.push_back(done / cpu);
        wallRates.push_back(done / wall);
        products += count;
    }
    if (!std::isfinite(checksum)) std::fprintf(stderr, "checksum not finite\n");

    Result r;
    r.rows = A.rows();
    r.perRow = perRow;
    r.nonzeros = A.nonZeros();
    r.matrixMB = 1e-6 * static_cast<double>(A.nonZeros()) * (sizeof(double) + sizeof(int));
    r.threads = omp_get_max_threads();
    r.products = products;
    r.nonzerosPerCpuSecond = median(cpuRates);
    r.nonzerosPerWallSecond = median(wallRates);
    r.cpuNsPerNonzero = 1e9 / r.nonzerosPerCpuSecond;
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    long rows = 100000;
    std::vector<int> perRow{100, 600};
    double blockSeconds = 0.3;
    int blocks = 5;
    std::string csvPath;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "bench_csrProduct: %s needs a value\n", arg.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (arg == "--rows") rows = static_cast<long>(std::stod(next()));
        else if (arg == "--nonzeros") {
            perRow.clear();
            std::stringstream list(next());
            for (std::string item; std::getline(list, item, ',');)
                if (!item.empty()) perRow.push_back(std::stoi(item));
        } else if (arg == "--seconds") blockSeconds = std::stod(next());
        else if (arg == "--blocks") blocks = std::max(1, std::stoi(next()));
        else if (arg == "--csv") csvPath = next();
        else {
            std::fprintf(stderr,
                         "usage: bench_csrProduct [--rows N] [--nonzeros K[,K...]] [--seconds S] [--blocks B] "
                         "[--csv FILE]\n");
            return 2;
        }
    }
    std::ofstream csv;
    if (!csvPath.empty()) {
        csv.open(csvPath);
        csv << "rows,nonzeros_per_row,nonzeros,matrix_MB,threads,products,cpu_ns_per_nonzero,"
               "nonzeros_per_cpu_s,nonzeros_per_wall_s\n";
    }
    std::printf("CSR y = A x (Eigen row-major, SPH-like lattice pattern), median of %d blocks of >= %g s CPU\n",
                blocks, blockSeconds);
    for (int k : perRow) {
        const Result r = measure(rows, k, blockSeconds, blocks);
        std::printf("rows %ld  nonzeros/row %d  nonzeros %ld  matrix %.0f MB  threads %d  products %ld  "
                    "%.4g ns/nonzero  %.4g nonzeros per CPU second (per core)  %.4g nonzeros per wall second\n",
                    r.rows, r.perRow, r.nonzeros, r.matrixMB, r.threads, r.products, r.cpuNsPerNonzero,
                    r.nonzerosPerCpuSecond, r.nonzerosPerWallSecond);
        std::fflush(stdout);
        if (csv)
            csv << r.rows << ',' << r.perRow << ',' << r.nonzeros << ',' << r.matrixMB << ',' << r.threads << ','
                << r.products << ',' << r.cpuNsPerNonzero << ',' << r.nonzerosPerCpuSecond << ','
                << r.nonzerosPerWallSecond << '\n';
    }
    return 0;
}
