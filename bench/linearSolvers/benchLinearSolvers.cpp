// Linear-solver benchmark: every method of src/linearSolvers on Dirichlet Poisson systems
// (the pressure system without shift, the hardest of SPEC.md sections 4-6) from the 5/7-point
// stencil and from SPH-like wider stencils, N = 1e4 .. 1e6. Writes one CSV row per
// (stencil, N, method): time of compute + solve, iterations, true residual.
//
// A second table (--openmp) compares, for CG, Eigen's transposed-view product (what the
// library uses), a lower-triangle selfadjoint product and an explicit row-major copy, at 1
// and 2 threads: Eigen parallelises sparse matrix-vector products only for row-major storage.
//
// Times are wall clock and process CPU time; on a shared machine the CPU time of a
// one-thread run is the steadier measure, and the cap applies to it.
//
// Usage: bench_linearSolvers [--out FILE.csv] [--openmp FILE.csv] [--cap SECONDS] [--quick]
//                            [--stencils NAME,NAME,...]   (2D_5point 2D_radius3 3D_7point 3D_radius2)
#include <omp.h>

#include <ctime>

#include <Eigen/IterativeLinearSolvers>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "LatticeLaplacian.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "linearSolvers/LinearSolver.hpp"

namespace {

using spherule::LinearSolver;
using spherule::LinearSolverSettings;
using spherule::SparseMatrix;
using spherule::Stopwatch;
using spherule::testing::LatticeSystemOptions;

struct Stencil {
    std::string name;
    int dimension;
    double radius;
    std::vector<int> cellsPerSide;  // N = cells^dimension ~ 1e4, 1e5, 1e6
};

struct Method {
    std::string solver;
    std::string preconditioner;
    std::string name() const
    {
        return solver == "CHOLMOD" || solver == "UMFPACK" ? solver : solver + "+" + preconditioner;
    }
};

// Process CPU time (all threads), seconds.
double cpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}

const double tolerance = 1e-8;
const int maxIter = 200000;

std::string csvEscape(std::string text)
{
    for (char& c : text)
        if (c == ',' || c == '\n' || c == '"') c = ';';
    return text;
}

void runMethods(const std::vector<Stencil>& stencils, const std::vector<Method>& methods, double cap,
                std::ostream& csv)
{
    csv << "stencil,dimension,N,nonZerosPerRow,method,seconds,cpuSeconds,computeSeconds,solveSeconds,"
           "iterations,residual,status\n";
    std::printf("%-12s %8s %6s %-24s %9s %9s %9s %9s %7s %9s %s\n", "stencil", "N", "nnz/r", "method",
                "total_s", "cpu_s", "compute_s", "solve_s", "iter", "residual", "status");
    for (const Stencil& stencil : stencils) {
        std::map<std::string, double> previousSeconds;  // per method, at the previous N
        std::map<std::string, long> previousSize;
        std::map<std::string, bool> overCap;
        for (int cells : stencil.cellsPerSide) {
            LatticeSystemOptions options;
            options.dimension = stencil.dimension;
            options.cellsPerSide = cells;
            options.radius = stencil.radius;
            const SparseMatrix A = spherule::testing::latticeLaplacian(options);
            const Eigen::VectorXd exact = spherule::testing::manufacturedSolution(A.rows());
            const Eigen::VectorXd b = A * exact;
            const double perRow = double(A.nonZeros()) / double(A.rows());
            for (const Method& method : methods) {
                const std::string name = method.name();
                auto row = [&](double seconds, double cpu, double compute, double solve, int iterations,
                               double residual, const std::string& status) {
                    csv << stencil.name << "," << stencil.dimension << "," << A.rows() << "," << perRow
                        << "," << name << "," << seconds << "," << cpu << "," << compute << "," << solve
                        << "," << iterations << "," << residual << "," << csvEscape(status) << "\n";
                    csv.flush();
                    std::printf("%-12s %8ld %6.1f %-24s %9.3f %9.3f %9.3f %9.3f %7d %9.2e %s\n",
                                stencil.name.c_str(), long(A.rows()), perRow, name.c_str(), seconds, cpu,
                                compute, solve, iterations, residual, status.c_str());
                    std::fflush(stdout);
                };
                if (overCap[name]) {
                    row(cap, cap, 0, 0, 0, 0, "skipped: exceeded the cap at a smaller N");
                    continue;
                }
                // Direct solvers grow at least like N^1.5 in 2D (nested dissection): skip a
                // size whose extrapolated time is far past the cap rather than run it for minutes.
                if (previousSeconds.count(name) > 0) {
                    const double growth = double(A.rows()) / double(previousSize[name]);
                    const double exponent = method.solver == "CHOLMOD" || method.solver == "UMFPACK"
                                                ? (stencil.dimension == 2 ? 1.5 : 2.0)
                                                : 1.5;
                    if (previousSeconds[name] * std::pow(growth, exponent) > 5 * cap) {
                        row(cap, cap, 0, 0, 0, 0, "skipped: extrapolated time > 5x cap");
                        overCap[name] = true;
                        continue;
                    }
                }
                LinearSolverSettings settings;
                settings.solver = method.solver;
                settings.preconditioner = method.preconditioner;
                settings.tolerance = tolerance;
                settings.maxIter = maxIter;
                const Stopwatch clock;
                const double cpuStart = cpuSeconds();
                try {
                    auto solver = LinearSolver::create("p", settings);
                    solver->compute(A, true);
                    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
                    const spherule::SolveReport report = solver->solve(b, x);
                    const double seconds = clock.seconds();
                    const double cpu = cpuSeconds() - cpuStart;
                    const bool exceeded = cpu > cap;
                    row(seconds, cpu, report.computeSeconds, report.seconds, report.iterations, report.residual,
                        exceeded ? "ok, exceeded the cap" : "ok");
                    if (exceeded) overCap[name] = true;
                    previousSeconds[name] = cpu;
                    previousSize[name] = long(A.rows());
                } catch (const std::exception& error) {
                    row(clock.seconds(), cpuSeconds() - cpuStart, 0, 0, 0, 0, std::string("failed: ") + error.what());
                    overCap[name] = true;
                }
            }
        }
    }
}

// One Eigen CG run (zero guess) on a matrix of the given storage.
template <class Solver, class Matrix>
void eigenRun(const std::string& label, const Matrix& A, const SparseMatrix& original, const Eigen::VectorXd& b,
              double copySeconds, int threads, const std::string& stencil, std::ostream& csv)
{
    Eigen::setNbThreads(threads);
    Solver solver;
    solver.setTolerance(tolerance);
    solver.setMaxIterations(maxIter);
    Stopwatch clock;
    const double cpuStart = cpuSeconds();
    solver.compute(A);
    const double compute = clock.seconds();
    clock.restart();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    x = solver.solveWithGuess(b, x);
    const double solve = clock.seconds();
    const double cpu = cpuSeconds() - cpuStart;
    const double residual = (b - original * x).norm() / b.norm();
    csv << stencil << "," << A.rows() << "," << label << "," << threads << "," << copySeconds << ","
        << compute << "," << solve << "," << cpu << "," << solver.iterations() << "," << residual << "\n";
    csv.flush();
    std::printf("%-12s %8ld %-44s %2d %8.3f %8.3f %8.3f %8.3f %6ld %9.2e\n", stencil.c_str(), long(A.rows()),
                label.c_str(), threads, copySeconds, compute, solve, cpu, long(solver.iterations()), residual);
    std::fflush(stdout);
}

void runOpenMpStudy(const std::vector<Stencil>& stencils, std::ostream& csv)
{
    using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
    using Jacobi = Eigen::DiagonalPreconditioner<double>;
    using IncompleteCholesky = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>;
    csv << "stencil,N,variant,threads,copySeconds,computeSeconds,solveSeconds,cpuSeconds,iterations,residual\n";
    std::printf("%-12s %8s %-44s %2s %8s %8s %8s %8s %6s %9s\n", "stencil", "N", "variant", "th", "copy_s",
                "compute", "solve_s", "cpu_s", "iter", "residual");
    for (const Stencil& stencil : stencils) {
        for (int cells : stencil.cellsPerSide) {
            LatticeSystemOptions options;
            options.dimension = stencil.dimension;
            options.cellsPerSide = cells;
            options.radius = stencil.radius;
            const SparseMatrix A = spherule::testing::latticeLaplacian(options);
            const Eigen::VectorXd b = A * spherule::testing::manufacturedSolution(A.rows());
            for (int threads : {1, 2}) {
                eigenRun<Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Jacobi>>(
                    "CG+jacobi colMajor Lower|Upper (transposed view)", A, A, b, 0, threads, stencil.name, csv);
                eigenRun<Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower, Jacobi>>(
                    "CG+jacobi colMajor Lower (selfadjoint view)", A, A, b, 0, threads, stencil.name, csv);
                Stopwatch copyClock;
                const RowMajorMatrix rowMajor = A;
                const double copySeconds = copyClock.seconds();
                eigenRun<Eigen::ConjugateGradient<RowMajorMatrix, Eigen::Lower | Eigen::Upper, Jacobi>>(
                    "CG+jacobi rowMajor copy Lower|Upper", rowMajor, A, b, copySeconds, threads, stencil.name, csv);
                eigenRun<Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, IncompleteCholesky>>(
                    "CG+IC colMajor Lower|Upper (transposed view)", A, A, b, 0, threads, stencil.name, csv);
                eigenRun<Eigen::BiCGSTAB<SparseMatrix, Jacobi>>("BiCGSTAB+jacobi colMajor", A, A, b, 0, threads,
                                                                stencil.name, csv);
                eigenRun<Eigen::BiCGSTAB<RowMajorMatrix, Jacobi>>("BiCGSTAB+jacobi rowMajor copy", rowMajor, A, b,
                                                                  copySeconds, threads, stencil.name, csv);
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv)
{
    std::string out = "linearSolvers.csv";
    std::string openMpOut;
    double cap = 60;
    bool quick = false;
    std::string only;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--out" && i + 1 < argc) out = argv[++i];
        else if (arg == "--openmp" && i + 1 < argc) openMpOut = argv[++i];
        else if (arg == "--cap" && i + 1 < argc) cap = std::stod(argv[++i]);
        else if (arg == "--quick") quick = true;
        else if (arg == "--stencils" && i + 1 < argc) only = std::string(",") + argv[++i] + ",";
        else {
            std::cerr << "usage: bench_linearSolvers [--out FILE.csv] [--openmp FILE.csv] [--cap SECONDS] [--quick] "
                         "[--stencils NAME,...]\n";
            return 1;
        }
    }
    std::printf("threads %d, tolerance %g, cap %g s\n", Eigen::nbThreads(), tolerance, cap);

    if (!openMpOut.empty()) {
        std::ofstream csv(openMpOut);
        const std::vector<Stencil> stencils{{"2D_radius3", 2, 3, {316}},
                                            {"2D_5point", 2, 1, {1000}},
                                            {"3D_radius2", 3, 2, {46}}};
        runOpenMpStudy(quick ? std::vector<Stencil>{{"2D_radius3", 2, 3, {100}}} : stencils, csv);
        return 0;
    }

    const std::vector<Stencil> all{{"2D_5point", 2, 1, {100, 316, 1000}},
                                   {"2D_radius3", 2, 3, {100, 316, 1000}},
                                   {"3D_7point", 3, 1, {22, 46}},
                                   {"3D_radius2", 3, 2, {22, 46}}};
    std::vector<Stencil> stencils;
    for (const Stencil& stencil : all)
        if (only.empty() || only.find("," + stencil.name + ",") != std::string::npos) stencils.push_back(stencil);
    const std::vector<Method> methods{{"CG", "jacobi"},       {"CG", "incompleteCholesky"}, {"CG", "none"},
                                      {"BiCGSTAB", "ILUT"},   {"BiCGSTAB", "jacobi"},       {"BiCGSTAB", "none"},
                                      {"CHOLMOD", "none"},    {"UMFPACK", "none"}};
    std::ofstream csv(out);
    runMethods(quick ? std::vector<Stencil>{{"2D_radius3", 2, 3, {100}}, {"3D_radius2", 3, 2, {22}}} : stencils,
               methods, cap, csv);
    return 0;
}
