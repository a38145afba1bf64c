// Linear-solver benchmark: the methods of src/linearSolvers on Dirichlet Poisson systems
// (the pressure system without shift, the hardest of SPEC.md sections 4-6) from the 5/7-point
// stencil and from SPH-like wider stencils, N = 1e4 .. 1e6 (2D) and 1e4 .. 3e5 (3D). Writes
// one CSV row per (stencil, N, method): time of compute + solve, iterations, true residual,
// peak memory. bench/linearSolvers/plot.py draws time and iterations against N.
//
// Each solve runs in a forked child process capped at --cap seconds of CPU time
// (RLIMIT_CPU) and --memory GiB of address space (RLIMIT_AS); a capped solve is reported
// with the cap as its time and status "cap: ...". Run with OMP_NUM_THREADS=1: on a machine
// shared with other work the thread CPU time (CLOCK_THREAD_CPUTIME_ID) is the steady
// measure and wall time is reported beside it.
//
// A second table (--openmp) compares, for CG, Eigen's transposed-view product (what the
// library uses), a lower-triangle selfadjoint product and an explicit row-major copy, at 1
// and 2 threads: Eigen parallelises sparse matrix-vector products only for row-major storage.
//
// Usage: bench_linearSolvers [--out FILE.csv] [--openmp FILE.csv] [--cap SECONDS] [--memory GIB]
//                            [--quick] [--stencils NAME,...] [--methods NAME,...] [--max-n N]
//   stencils: 2D_5point 2D_radius3 3D_7point 3D_radius2 (default 2D_radius3,3D_radius2)
//   methods:  CG+jacobi CG+incompleteCholesky CG+amg CG+none BiCGSTAB+ILUT BiCGSTAB+jacobi
//             BiCGSTAB+none CHOLMOD UMFPACK (default: CG+jacobi, CG+incompleteCholesky, CG+amg,
//             BiCGSTAB+ILUT, CHOLMOD, UMFPACK)
#include <omp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ctime>

#include <Eigen/IterativeLinearSolvers>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <thread>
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
    std::vector<int> cellsPerSide;  // N = cells^dimension
};

struct Method {
    std::string solver;
    std::string preconditioner;
    std::string name() const
    {
        return solver == "CHOLMOD" || solver == "UMFPACK" ? solver : solver + "+" + preconditioner;
    }
};

double clockSeconds(clockid_t clock)
{
    timespec now{};
    clock_gettime(clock, &now);
    return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}
// CPU time of the calling thread, and of the whole process (all threads).
double threadCpuSeconds() { return clockSeconds(CLOCK_THREAD_CPUTIME_ID); }
double cpuSeconds() { return clockSeconds(CLOCK_PROCESS_CPUTIME_ID); }

const double tolerance = 1e-8;
const int maxIter = 200000;

std::string csvEscape(std::string text)
{
    for (char& c : text)
        if (c == ',' || c == '\n' || c == '"') c = ';';
    return text;
}

// What a child process reports back through its pipe.
struct Outcome {
    double seconds = 0, threadCpu = 0, processCpu = 0, compute = 0, solve = 0, residual = 0;
    int iterations = 0;
    long peakRssKiB = 0;
    char status[240] = {};
};

void setStatus(Outcome& outcome, const std::string& text)
{
    std::snprintf(outcome.status, sizeof outcome.status, "%s", text.c_str());
}

// One compute + solve from a zero guess, in this (child) process.
Outcome solveOnce(const Method& method, const SparseMatrix& A, const Eigen::VectorXd& b)
{
    Outcome outcome;
    LinearSolverSettings settings;
    settings.solver = method.solver;
    settings.preconditioner = method.preconditioner;
    settings.tolerance = tolerance;
    settings.maxIter = maxIter;
    if (method.preconditioner == "amg") {
        // hypre's first use starts MPI (a one-off of the process, ~0.1 s): not the solver's cost.
        SparseMatrix identity(2, 2);
        identity.setIdentity();
        identity.makeCompressed();
        auto warmUp = LinearSolver::create("warmUp", settings);
        warmUp->compute(identity, true);
    }
    const Stopwatch clock;
    const double threadStart = threadCpuSeconds(), processStart = cpuSeconds();
    try {
        auto solver = LinearSolver::create("p", settings);
        solver->compute(A, true);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
        const spherule::SolveReport report = solver->solve(b, x);
        outcome.compute = report.computeSeconds;
        outcome.solve = report.seconds;
        outcome.iterations = report.iterations;
        outcome.residual = report.residual;
        setStatus(outcome, "ok");
    } catch (const std::bad_alloc&) {
        setStatus(outcome, "cap: memory");
    } catch (const std::exception& error) {
        const std::string what = error.what();
        const bool memory = what.find("memory") != std::string::npos;  // CHOLMOD/UMFPACK out of memory
        setStatus(outcome, (memory ? "cap: memory (" : "failed: (") + what + ")");
    }
    outcome.seconds = clock.seconds();
    outcome.threadCpu = threadCpuSeconds() - threadStart;
    outcome.processCpu = cpuSeconds() - processStart;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    outcome.peakRssKiB = usage.ru_maxrss;
    return outcome;
}

// solveOnce in a child limited to capSeconds of CPU and capBytes of address space. The
// parent also stops a child that runs past 10x the cap in wall time (a stalled machine).
Outcome solveCapped(const Method& method, const SparseMatrix& A, const Eigen::VectorXd& b, double capSeconds,
                    double capBytes)
{
    int channel[2];
    if (pipe(channel) != 0) throw spherule::Error("bench: pipe() failed");
    std::fflush(stdout);
    const Stopwatch wall;
    const pid_t child = fork();
    if (child < 0) throw spherule::Error("bench: fork() failed");
    if (child == 0) {
        close(channel[0]);
        // The child inherits the parent's peak RSS: reset it (Linux >= 4.0) so that
        // peakRssMiB is this solve's (with the matrix pages it reads).
        if (FILE* refs = std::fopen("/proc/self/clear_refs", "w")) {
            std::fputs("5", refs);
            std::fclose(refs);
        }
        rlimit cpu{};
        cpu.rlim_cur = static_cast<rlim_t>(std::ceil(capSeconds));
        cpu.rlim_max = cpu.rlim_cur + 5;
        setrlimit(RLIMIT_CPU, &cpu);
        rlimit memory{};
        memory.rlim_cur = memory.rlim_max = static_cast<rlim_t>(capBytes);
        setrlimit(RLIMIT_AS, &memory);
        const Outcome outcome = solveOnce(method, A, b);
        const ssize_t written = write(channel[1], &outcome, sizeof outcome);
        _exit(written == static_cast<ssize_t>(sizeof outcome) ? 0 : 1);
    }
    close(channel[1]);
    int status = 0;
    while (waitpid(child, &status, WNOHANG) == 0) {
        if (wall.seconds() > 10 * capSeconds) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    Outcome outcome;
    const ssize_t got = read(channel[0], &outcome, sizeof outcome);
    close(channel[0]);
    if (got == static_cast<ssize_t>(sizeof outcome)) return outcome;
    outcome = Outcome{};
    outcome.seconds = wall.seconds();
    if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL) &&
        wall.seconds() <= 10 * capSeconds)
        setStatus(outcome, "cap: cpu time");
    else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        setStatus(outcome, "cap: wall time 10x the cpu cap");
    else if (WIFSIGNALED(status))
        setStatus(outcome, "cap: memory (child ended by signal " + std::to_string(WTERMSIG(status)) + ")");
    else
        setStatus(outcome, "failed: child exit " + std::to_string(WEXITSTATUS(status)));
    return outcome;
}

void runMethods(const std::vector<Stencil>& stencils, const std::vector<Method>& methods, double cap,
                double capBytes, long maxN, std::ostream& csv)
{
    csv << "stencil,dimension,N,nonZerosPerRow,method,seconds,threadCpuSeconds,processCpuSeconds,computeSeconds,"
           "solveSeconds,iterations,residual,peakRssMiB,status\n";
    std::printf("%-11s %8s %5s %-22s %8s %8s %8s %8s %6s %8s %7s %s\n", "stencil", "N", "nnz/r", "method",
                "wall_s", "cpu_s", "compute", "solve", "iter", "residual", "rssMiB", "status");
    for (const Stencil& stencil : stencils) {
        std::map<std::string, double> previousCpu;  // per method, at the previous N
        std::map<std::string, long> previousSize;
        std::map<std::string, bool> capped;
        for (int cells : stencil.cellsPerSide) {
            LatticeSystemOptions options;
            options.dimension = stencil.dimension;
            options.cellsPerSide = cells;
            options.radius = stencil.radius;
            if (std::pow(double(cells), stencil.dimension) > double(maxN)) continue;
            const SparseMatrix A = spherule::testing::latticeLaplacian(options);
            const Eigen::VectorXd exact = spherule::testing::manufacturedSolution(A.rows());
            const Eigen::VectorXd b = A * exact;
            const double perRow = double(A.nonZeros()) / double(A.rows());
            for (const Method& method : methods) {
                const std::string name = method.name();
                auto row = [&](const Outcome& o) {
                    const std::string status = o.status;
                    const bool isCapped = status.rfind("cap", 0) == 0 || status.rfind("skipped", 0) == 0;
                    // A capped solve reports the cap as its time.
                    const double cpu = isCapped ? cap : o.threadCpu;
                    csv << stencil.name << "," << stencil.dimension << "," << A.rows() << "," << perRow << ","
                        << name << "," << o.seconds << "," << cpu << "," << (isCapped ? cap : o.processCpu) << ","
                        << o.compute << "," << o.solve << "," << o.iterations << "," << o.residual << ","
                        << double(o.peakRssKiB) / 1024 << "," << csvEscape(status) << "\n";
                    csv.flush();
                    std::printf("%-11s %8ld %5.1f %-22s %8.3f %8.3f %8.3f %8.3f %6d %8.1e %7.0f %s\n",
                                stencil.name.c_str(), long(A.rows()), perRow, name.c_str(), o.seconds, cpu,
                                o.compute, o.solve, o.iterations, o.residual, double(o.peakRssKiB) / 1024,
                                status.c_str());
                    std::fflush(stdout);
                };
                Outcome skipped;
                if (capped[name]) {
                    setStatus(skipped, "skipped: reached the cap at a smaller N");
                    row(skipped);
                    continue;
                }
                // Direct solvers grow at least like N^1.5 in 2D (nested dissection), N^2 in
                // 3D; a size whose extrapolated time is past 3x the cap is reported as capped
                // without spending the cap's minute on it.
                if (previousCpu.count(name) > 0) {
                    const double growth = double(A.rows()) / double(previousSize[name]);
                    const bool direct = method.solver == "CHOLMOD" || method.solver == "UMFPACK";
                    const double exponent = direct ? (stencil.dimension == 2 ? 1.5 : 2.0) : 1.0;
                    const double predicted = previousCpu[name] * std::pow(growth, exponent);
                    if (predicted > 3 * cap) {
                        setStatus(skipped, "skipped: extrapolated cpu time " + std::to_string(int(predicted)) +
                                               " s > 3x cap");
                        row(skipped);
                        capped[name] = true;
                        continue;
                    }
                }
                const Outcome outcome = solveCapped(method, A, b, cap, capBytes);
                row(outcome);
                const std::string status = outcome.status;
                if (status != "ok") capped[name] = true;
                previousCpu[name] = outcome.threadCpu;
                previousSize[name] = long(A.rows());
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
    double memoryGiB = 8;
    long maxN = 1000000;
    bool quick = false;
    std::string onlyStencils = ",2D_radius3,3D_radius2,";
    std::string onlyMethods = ",CG+jacobi,CG+incompleteCholesky,CG+amg,BiCGSTAB+ILUT,CHOLMOD,UMFPACK,";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--out" && i + 1 < argc) out = argv[++i];
        else if (arg == "--openmp" && i + 1 < argc) openMpOut = argv[++i];
        else if (arg == "--cap" && i + 1 < argc) cap = std::stod(argv[++i]);
        else if (arg == "--memory" && i + 1 < argc) memoryGiB = std::stod(argv[++i]);
        else if (arg == "--max-n" && i + 1 < argc) maxN = std::stol(argv[++i]);
        else if (arg == "--quick") quick = true;
        else if (arg == "--stencils" && i + 1 < argc) onlyStencils = std::string(",") + argv[++i] + ",";
        else if (arg == "--methods" && i + 1 < argc) onlyMethods = std::string(",") + argv[++i] + ",";
        else {
            std::cerr << "usage: bench_linearSolvers [--out FILE.csv] [--openmp FILE.csv] [--cap SECONDS] "
                         "[--memory GIB] [--max-n N] [--quick] [--stencils NAME,...] [--methods NAME,...]\n";
            return 1;
        }
    }
    std::printf("threads %d, tolerance %g, cap %g s cpu and %g GiB per solve\n", Eigen::nbThreads(), tolerance,
                cap, memoryGiB);
    if (Eigen::nbThreads() > 1 && openMpOut.empty())
        std::printf("note: thread CPU time covers the main thread only; set OMP_NUM_THREADS=1\n");

    if (!openMpOut.empty()) {
        std::ofstream csv(openMpOut);
        const std::vector<Stencil> stencils{{"2D_radius3", 2, 3, {316}},
                                            {"2D_5point", 2, 1, {1000}},
                                            {"3D_radius2", 3, 2, {46}}};
        runOpenMpStudy(quick ? std::vector<Stencil>{{"2D_radius3", 2, 3, {100}}} : stencils, csv);
        return 0;
    }

    // N = 1e4, 4e4, 1e5, 4e5, 1e6 in 2D; 1e4, 4e4, 1e5, 3e5 in 3D.
    const std::vector<Stencil> all{{"2D_5point", 2, 1, {100, 200, 316, 632, 1000}},
                                   {"2D_radius3", 2, 3, {100, 200, 316, 632, 1000}},
                                   {"3D_7point", 3, 1, {22, 34, 46, 67}},
                                   {"3D_radius2", 3, 2, {22, 34, 46, 67}}};
    std::vector<Stencil> stencils;
    for (const Stencil& stencil : all)
        if (onlyStencils.find("," + stencil.name + ",") != std::string::npos) stencils.push_back(stencil);
    const std::vector<Method> allMethods{{"CG", "jacobi"},       {"CG", "incompleteCholesky"}, {"CG", "amg"},
                                         {"CG", "none"},         {"BiCGSTAB", "ILUT"},         {"BiCGSTAB", "jacobi"},
                                         {"BiCGSTAB", "none"},   {"CHOLMOD", "none"},          {"UMFPACK", "none"}};
    std::vector<Method> methods;
    for (const Method& method : allMethods)
        if (onlyMethods.find("," + method.name() + ",") != std::string::npos) methods.push_back(method);
    std::ofstream csv(out);
    runMethods(quick ? std::vector<Stencil>{{"2D_radius3", 2, 3, {100}}, {"3D_radius2", 3, 2, {22}}} : stencils,
               methods, cap, memoryGiB * 1024 * 1024 * 1024, maxN, csv);
    return 0;
}
