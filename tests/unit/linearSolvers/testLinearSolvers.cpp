// Linear solvers on lattice Laplacians with manufactured solutions (ARCHITECTURE.md "Tests").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "linearSolvers/LinearSolver.hpp"
#include "LatticeLaplacian.hpp"

namespace spherule {
namespace {

using testing::LatticeSystemOptions;
using testing::latticeLaplacian;
using testing::manufacturedSolution;

struct Method {
    std::string solver;
    std::string preconditioner;
    bool iterative() const { return solver == "CG" || solver == "BiCGSTAB"; }
    std::string name() const { return iterative() ? solver + "_" + preconditioner : solver; }
};

const std::vector<Method> symmetricMethods{
    {"CG", "jacobi"},     {"CG", "incompleteCholesky"}, {"CG", "amg"},  {"CG", "none"},
    {"BiCGSTAB", "ILUT"}, {"BiCGSTAB", "jacobi"},       {"BiCGSTAB", "none"},
    {"CHOLMOD", "none"},  {"UMFPACK", "none"}};
const std::vector<Method> nonSymmetricMethods{
    {"BiCGSTAB", "ILUT"}, {"BiCGSTAB", "jacobi"}, {"BiCGSTAB", "none"}, {"UMFPACK", "none"}};

LinearSolverSettings settingsFor(const Method& method, double tolerance = 1e-10, int maxIter = 5000)
{
    LinearSolverSettings settings;
    settings.solver = method.solver;
    settings.preconditioner = method.preconditioner;
    settings.tolerance = tolerance;
    settings.maxIter = maxIter;
    return settings;
}

double trueRelativeResidual(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x)
{
    return (b - A * x).norm() / b.norm();
}

// Upper bound on the condition number: Gershgorin for lambda_max, and lambda_min >= shift
// because the lattice Laplacian without the shift is diagonally dominant (positive
// semi-definite when symmetric).
double conditionBound(const SparseMatrix& A, double shift)
{
    Eigen::VectorXd rowSums = Eigen::VectorXd::Zero(A.rows());
    for (int column = 0; column < A.outerSize(); ++column)
        for (SparseMatrix::InnerIterator it(A, column); it; ++it) rowSums[it.row()] += std::abs(it.value());
    return rowSums.maxCoeff() / shift;
}

struct SystemCase {
    int dimension;
    int cellsPerSide;
    double radius;
    std::string name;
};

const std::vector<SystemCase> systemCases{
    {2, 60, 1, "2D_5point"}, {2, 60, 3, "2D_radius3"}, {3, 16, 1, "3D_7point"}, {3, 14, 2, "3D_radius2"}};

class ManufacturedSolution : public ::testing::TestWithParam<std::tuple<Method, SystemCase>> {};

TEST_P(ManufacturedSolution, MeetsToleranceAndErrorBound)
{
    const auto& [method, system] = GetParam();
    const double shift = 0.05;
    LatticeSystemOptions options;
    options.dimension = system.dimension;
    options.cellsPerSide = system.cellsPerSide;
    options.radius = system.radius;
    options.shift = shift;
    const SparseMatrix A = latticeLaplacian(options);
    ASSERT_GT(A.rows(), 2500);
    const Eigen::VectorXd exact = manufacturedSolution(A.rows());
    const Eigen::VectorXd b = A * exact;

    const double tolerance = 1e-10;
    auto solver = LinearSolver::create("T", settingsFor(method, tolerance));
    solver->compute(A, true);
    Eigen::VectorXd x;
    const SolveReport report = solver->solve(b, x);

    const double residual = trueRelativeResidual(A, b, x);
    EXPECT_LE(residual, tolerance);
    EXPECT_NEAR(report.residual, residual, 1e-3 * tolerance);
    EXPECT_TRUE(report.converged);
    EXPECT_EQ(report.system, "T");
    // |e|/|x| <= cond(A) |r|/|b|
    EXPECT_LE((x - exact).norm() / exact.norm(), conditionBound(A, shift) * residual);
    if (method.iterative()) {
        EXPECT_EQ(report.method, method.solver + "+" + method.preconditioner);
        EXPECT_GT(report.iterations, 0);
        EXPECT_LE(report.iterations, 5000);
    } else {
        EXPECT_EQ(report.method, method.solver);
        EXPECT_GE(report.iterations, 1);
    }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ManufacturedSolution,
                         ::testing::Combine(::testing::ValuesIn(symmetricMethods),
                                            ::testing::ValuesIn(systemCases)),
                         [](const auto& nameInfo) {
                             return std::get<0>(nameInfo.param).name() + "_" + std::get<1>(nameInfo.param).name;
                         });

TEST(LinearSolver, PreconditionersCutIterations)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 60;
    options.radius = 3;
    options.shift = 1e-3;
    const SparseMatrix A = latticeLaplacian(options);
    const Eigen::VectorXd b = A * manufacturedSolution(A.rows());
    auto iterations = [&](const Method& method) {
        auto solver = LinearSolver::create("p", settingsFor(method, 1e-8));
        solver->compute(A, true);
        Eigen::VectorXd x;
        return solver->solve(b, x).iterations;
    };
    const int none = iterations({"CG", "none"});
    const int incompleteCholesky = iterations({"CG", "incompleteCholesky"});
    EXPECT_LT(incompleteCholesky, none / 2);
    EXPECT_LT(iterations({"BiCGSTAB", "ILUT"}), iterations({"BiCGSTAB", "none"}) / 2);
}

// Multigrid's point: on the pressure system (SPH-like radius-3 pair weights, free-surface
// Dirichlet rows, no shift) the condition number grows like N in 2D, so CG+IC's iterations
// tend to double when N grows 4x (sqrt(cond) with IC's constant factor); one BoomerAMG V-cycle
// per iteration keeps the count flat. Measured at tolerance 1e-8, N = 1e4 -> 4e4: CG+amg 5 -> 5,
// CG+IC 30 -> 48 (pre-asymptotic: 73 at 1e5, bench/linearSolvers).
TEST(LinearSolver, AmgIterationsStayFlatAsNGrows)
{
    auto solveWith = [](const Method& method, int cells) {
        LatticeSystemOptions options;
        options.cellsPerSide = cells;
        options.radius = 3;
        const SparseMatrix A = latticeLaplacian(options);
        const Eigen::VectorXd exact = manufacturedSolution(A.rows());
        const Eigen::VectorXd b = A * exact;
        const double tolerance = 1e-8;
        auto solver = LinearSolver::create("p", settingsFor(method, tolerance));
        solver->compute(A, true);
        Eigen::VectorXd x;
        const SolveReport report = solver->solve(b, x);
        EXPECT_LE(trueRelativeResidual(A, b, x), tolerance) << method.name() << " N " << A.rows();
        return report.iterations;
    };
    const Method amg{"CG", "amg"}, ic{"CG", "incompleteCholesky"};
    const int amgSmall = solveWith(amg, 100), amgLarge = solveWith(amg, 200);  // N = 1e4, 4e4
    const int icSmall = solveWith(ic, 100), icLarge = solveWith(ic, 200);
    EXPECT_LT(double(amgLarge) / amgSmall, 1.5) << "CG+amg: " << amgSmall << " -> " << amgLarge;
    EXPECT_GT(double(icLarge) / icSmall, 1.3) << "CG+IC: " << icSmall << " -> " << icLarge;
    EXPECT_LT(amgLarge, icLarge);
}

// reusePreconditioner: a later matrix of another pattern (a wider stencil, as after particles
// moved) and other values is solved to tolerance on that matrix with the kept preconditioner
// - a solve against the old matrix would leave a residual of order 1 on the new one.
class ReusedPreconditioner : public ::testing::TestWithParam<Method> {};

// A 2D lattice Laplacian of the given stencil radius and diagonal shift.
SparseMatrix squareLattice(int cellsPerSide, double radius, double shift)
{
    LatticeSystemOptions options;
    options.cellsPerSide = cellsPerSide;
    options.radius = radius;
    options.shift = shift;
    return latticeLaplacian(options);
}

TEST_P(ReusedPreconditioner, MeetsToleranceOnTheNewMatrix)
{
    const SparseMatrix first = squareLattice(50, 2, 0.05);
    const SparseMatrix second = squareLattice(50, 2.3, 0.08);
    ASSERT_NE(second.nonZeros(), first.nonZeros());
    const Eigen::VectorXd exact = manufacturedSolution(first.rows());

    LinearSolverSettings settings = settingsFor(GetParam(), 1e-10);
    settings.reusePreconditioner = 2;
    auto solver = LinearSolver::create("p", settings);
    Eigen::VectorXd x;
    solver->compute(first, true);
    const int fresh = solver->solve(first * exact, x).iterations;
    for (int step = 0; step < 3; ++step) {  // two computes keep it, the third rebuilds
        const SparseMatrix& A = step % 2 == 0 ? second : first;
        const Eigen::VectorXd b = A * exact;
        solver->compute(A, true);
        x.setZero(A.rows());
        const SolveReport report = solver->solve(b, x);
        EXPECT_TRUE(report.converged);
        EXPECT_LE(trueRelativeResidual(A, b, x), 1e-10) << "step " << step;
        EXPECT_LE((x - exact).norm() / exact.norm(), 1e-7) << "step " << step;
        EXPECT_GT(report.iterations, 0);
        EXPECT_LT(report.iterations, 3 * fresh + 10) << "step " << step << ", fresh " << fresh;
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, ReusedPreconditioner,
                         ::testing::Values(Method{"CG", "jacobi"}, Method{"CG", "incompleteCholesky"},
                                           Method{"CG", "amg"}, Method{"BiCGSTAB", "ILUT"}),
                         [](const auto& nameInfo) { return nameInfo.param.name(); });

// CHOLMOD with reusePreconditioner: a matrix near the factored one (particles moved a little)
// is solved by CG with the kept factor in a few iterations; a far one (another stencil) is
// still solved to tolerance, by a fresh factorisation once CG gives up or needs too many.
TEST(KeptFactor, SolvesNearbyMatricesInAFewIterationsAndFarOnesToTolerance)
{
    const SparseMatrix factored = squareLattice(40, 2, 0.05);
    const SparseMatrix nearby = squareLattice(40, 2, 0.0505);
    const SparseMatrix far = squareLattice(40, 2.6, 0.2);
    const Eigen::VectorXd exact = manufacturedSolution(factored.rows());

    LinearSolverSettings settings = settingsFor(Method{"CHOLMOD", "none"}, 1e-10);
    settings.reusePreconditioner = 5;
    auto solver = LinearSolver::create("p", settings);
    Eigen::VectorXd x;
    solver->compute(factored, true);
    EXPECT_EQ(solver->solve(factored * exact, x).iterations, 1);  // the direct solve
    for (const SparseMatrix* A : {&nearby, &far}) {
        const Eigen::VectorXd b = *A * exact;
        solver->compute(*A, true);
        x.setZero(A->rows());
        const SolveReport report = solver->solve(b, x);
        EXPECT_TRUE(report.converged);
        EXPECT_LE(trueRelativeResidual(*A, b, x), 1e-10);
        EXPECT_LE((x - exact).norm() / exact.norm(), 1e-7);
        if (A == &nearby) {
            EXPECT_LE(report.iterations, 4) << "kept factor, nearby matrix";
        }
    }
}

class NonSymmetric : public ::testing::TestWithParam<Method> {};

TEST_P(NonSymmetric, ConvectionDiffusion)
{
    for (int dimension : {2, 3}) {
        LatticeSystemOptions options;
        options.dimension = dimension;
        options.cellsPerSide = dimension == 2 ? 60 : 16;
        options.shift = 0.05;
        options.convection = 2;
        const SparseMatrix A = latticeLaplacian(options);
        const SparseMatrix transpose = A.transpose();
        ASSERT_GT((A - transpose).norm(), 0.5 * A.norm() / std::sqrt(double(A.rows())));
        const Eigen::VectorXd exact = manufacturedSolution(A.rows());
        const Eigen::VectorXd b = A * exact;

        auto solver = LinearSolver::create("U", settingsFor(GetParam(), 1e-10));
        solver->compute(A, true);
        Eigen::VectorXd x;
        const SolveReport report = solver->solve(b, x);
        EXPECT_TRUE(report.converged);
        EXPECT_LE(trueRelativeResidual(A, b, x), 1e-10);
        EXPECT_LE((x - exact).norm() / exact.norm(), 1e-7);
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, NonSymmetric, ::testing::ValuesIn(nonSymmetricMethods),
                         [](const auto& nameInfo) { return nameInfo.param.name(); });

class EveryMethod : public ::testing::TestWithParam<Method> {};

TEST_P(EveryMethod, PatternReuseWithNewValues)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 50;
    options.radius = 2;
    options.shift = 0.1;
    const SparseMatrix first = latticeLaplacian(options);
    // Same pattern, other values: a different time-step shift and scaled weights.
    SparseMatrix second = 3.0 * first;
    for (int k = 0; k < second.outerSize(); ++k) second.coeffRef(k, k) += 0.7;
    second.makeCompressed();
    ASSERT_EQ(second.nonZeros(), first.nonZeros());

    const Eigen::VectorXd exact = manufacturedSolution(first.rows());
    auto solver = LinearSolver::create("U", settingsFor(GetParam(), 1e-10));
    Eigen::VectorXd x;
    solver->compute(first, true);
    solver->solve(first * exact, x);
    EXPECT_LE((x - exact).norm() / exact.norm(), 1e-7);

    solver->compute(second, false);
    x.setZero();
    const Eigen::VectorXd b = second * exact;
    const SolveReport report = solver->solve(b, x);
    EXPECT_LE(trueRelativeResidual(second, b, x), 1e-10);
    EXPECT_LE((x - exact).norm() / exact.norm(), 1e-7);
    EXPECT_TRUE(report.converged);
}

TEST_P(EveryMethod, SeveralRightHandSidesShareOneCompute)
{
    LatticeSystemOptions options;
    options.dimension = 3;
    options.cellsPerSide = 14;
    options.radius = 2;
    options.shift = 0.1;
    const SparseMatrix A = latticeLaplacian(options);
    auto solver = LinearSolver::create("U", settingsFor(GetParam(), 1e-10));
    solver->compute(A, true);
    for (int component = 0; component < 3; ++component) {
        const Eigen::VectorXd exact = manufacturedSolution(A.rows()).array() * (component + 1.0) + component;
        const Eigen::VectorXd b = A * exact;
        Eigen::VectorXd x;
        solver->solve(b, x);
        EXPECT_LE(trueRelativeResidual(A, b, x), 1e-10) << "component " << component;
    }
}

TEST_P(EveryMethod, NewPatternAfterBrokenPromiseIsStillSolved)
{
    // patternChanged = false with another size: the solver must notice, not reuse.
    LatticeSystemOptions options;
    options.cellsPerSide = 30;
    options.shift = 0.1;
    const SparseMatrix small = latticeLaplacian(options);
    options.cellsPerSide = 40;
    options.radius = 2;
    const SparseMatrix large = latticeLaplacian(options);
    auto solver = LinearSolver::create("p", settingsFor(GetParam(), 1e-10));
    solver->compute(small, true);
    solver->compute(large, false);
    const Eigen::VectorXd b = large * manufacturedSolution(large.rows());
    Eigen::VectorXd x;
    solver->solve(b, x);
    EXPECT_LE(trueRelativeResidual(large, b, x), 1e-10);
}

TEST_P(EveryMethod, ZeroRightHandSideGivesZero)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 20;
    options.shift = 0.1;
    const SparseMatrix A = latticeLaplacian(options);
    auto solver = LinearSolver::create("p", settingsFor(GetParam()));
    solver->compute(A, true);
    Eigen::VectorXd x = Eigen::VectorXd::Constant(A.rows(), 3.0);
    const SolveReport report = solver->solve(Eigen::VectorXd::Zero(A.rows()), x);
    EXPECT_TRUE(report.converged);
    EXPECT_EQ(report.residual, 0);
    EXPECT_EQ(x.size(), A.rows());
    EXPECT_EQ(x.lpNorm<Eigen::Infinity>(), 0);
}

TEST_P(EveryMethod, NonFiniteInputIsAnError)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 20;
    options.shift = 0.1;
    SparseMatrix A = latticeLaplacian(options);
    auto solver = LinearSolver::create("p", settingsFor(GetParam()));
    solver->compute(A, true);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
    b[17] = std::numeric_limits<double>::quiet_NaN();
    Eigen::VectorXd x;
    try {
        solver->solve(b, x);
        FAIL() << "NaN in b accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("right-hand side row 17"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("linear solver for p"), std::string::npos) << error.what();
    }
    A.coeffRef(5, 5) = std::numeric_limits<double>::infinity();
    try {
        solver->compute(A, false);
        FAIL() << "infinite matrix entry accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("(5, 5)"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("non-finite"), std::string::npos) << error.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::ValuesIn(symmetricMethods),
                         [](const auto& nameInfo) { return nameInfo.param.name(); });

class IterativeMethod : public ::testing::TestWithParam<Method> {};

TEST_P(IterativeMethod, WarmStartReducesIterations)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 60;
    options.radius = 3;
    options.shift = 0.01;
    const SparseMatrix A = latticeLaplacian(options);
    const Eigen::VectorXd exact = manufacturedSolution(A.rows());
    const Eigen::VectorXd b = A * exact;
    auto solver = LinearSolver::create("p", settingsFor(GetParam(), 1e-10));
    solver->compute(A, true);

    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const int cold = solver->solve(b, x).iterations;

    // The last step's solution: a small smooth-plus-rough change from this one.
    Eigen::VectorXd guess = exact;
    for (Eigen::Index i = 0; i < guess.size(); ++i) guess[i] *= 1 + 1e-5 * std::sin(0.7 * double(i));
    x = guess;
    const SolveReport warm = solver->solve(b, x);
    EXPECT_TRUE(warm.converged);
    EXPECT_LE(trueRelativeResidual(A, b, x), 1e-10);
    EXPECT_LT(warm.iterations, cold) << "cold " << cold << ", warm " << warm.iterations;
    EXPECT_GT(warm.iterations, 0);

    x = exact;
    EXPECT_EQ(solver->solve(b, x).iterations, 0);
}

TEST_P(IterativeMethod, NonConvergenceThrowsWithDiagnosis)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 40;
    options.radius = 2;
    const SparseMatrix A = latticeLaplacian(options);
    auto solver = LinearSolver::create("p", settingsFor(GetParam(), 1e-8, 2));
    solver->compute(A, true);
    Eigen::VectorXd x;
    try {
        solver->solve(A * manufacturedSolution(A.rows()), x);
        FAIL() << "no exception";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("linear solver for p (" + GetParam().solver + "+" + GetParam().preconditioner + ")"),
                  std::string::npos) << message;
        EXPECT_NE(message.find("no convergence in 2 iterations"), std::string::npos) << message;
        EXPECT_NE(message.find("tolerance 1e-08"), std::string::npos) << message;
        EXPECT_NE(message.find("raise maxIter"), std::string::npos) << message;
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, IterativeMethod,
                         ::testing::Values(Method{"CG", "jacobi"}, Method{"CG", "incompleteCholesky"},
                                           Method{"CG", "amg"}, Method{"CG", "none"}, Method{"BiCGSTAB", "ILUT"},
                                           Method{"BiCGSTAB", "jacobi"}, Method{"BiCGSTAB", "none"}),
                         [](const auto& nameInfo) { return nameInfo.param.name(); });

TEST(LinearSolver, CholmodRejectsIndefiniteMatrix)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 40;
    options.shift = -1;  // eigenvalues of the 5-point part span (0, 8): now some are negative
    const SparseMatrix A = latticeLaplacian(options);
    auto solver = LinearSolver::create("p", settingsFor({"CHOLMOD", "none"}));
    try {
        solver->compute(A, true);
        FAIL() << "indefinite matrix factorised";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("linear solver for p (CHOLMOD)"), std::string::npos) << message;
        EXPECT_NE(message.find("not positive definite"), std::string::npos) << message;
        EXPECT_NE(message.find("UMFPACK or BiCGSTAB"), std::string::npos) << message;
    }
    Eigen::VectorXd x;
    EXPECT_THROW(solver->solve(Eigen::VectorXd::Ones(A.rows()), x), Error);  // no stale factor

    // The same matrix is fine for a non-symmetric method.
    auto lu = LinearSolver::create("p", settingsFor({"UMFPACK", "none"}));
    lu->compute(A, true);
    const Eigen::VectorXd exact = manufacturedSolution(A.rows());
    lu->solve(A * exact, x);
    EXPECT_LE((x - exact).norm() / exact.norm(), 1e-8);
}

TEST(LinearSolver, UmfpackRejectsSingularMatrix)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 20;
    options.shift = 0.1;
    SparseMatrix A = latticeLaplacian(options);
    A.prune([](int row, int, double) { return row != 7; });  // an empty row
    A.makeCompressed();
    auto solver = LinearSolver::create("p", settingsFor({"UMFPACK", "none"}));
    try {
        solver->compute(A, true);
        FAIL() << "singular matrix factorised";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("singular"), std::string::npos) << error.what();
    }
}

TEST(LinearSolver, CgOnIndefiniteMatrixFailsLoudly)
{
    LatticeSystemOptions options;
    options.cellsPerSide = 40;
    options.shift = -1;
    const SparseMatrix A = latticeLaplacian(options);
    auto solver = LinearSolver::create("p", settingsFor({"CG", "jacobi"}, 1e-8, 200));
    solver->compute(A, true);
    Eigen::VectorXd x;
    EXPECT_THROW(solver->solve(A * manufacturedSolution(A.rows()), x), Error);
}

TEST(LinearSolver, SettingsAreChecked)
{
    auto rejected = [](LinearSolverSettings settings, const std::string& expected) {
        try {
            LinearSolver::create("p", settings);
            ADD_FAILURE() << "accepted " << settings.solver << "+" << settings.preconditioner;
        } catch (const Error& error) {
            EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
        }
    };
    LinearSolverSettings settings;
    settings.preconditioner = "ILUT";
    rejected(settings, "CG needs a symmetric preconditioner");
    settings.solver = "BiCGSTAB";
    settings.preconditioner = "incompleteCholesky";
    rejected(settings, "use ILUT or jacobi");
    settings.solver = "GMRES";
    rejected(settings, "unknown linear solver 'GMRES' (choose one of CG BiCGSTAB CHOLMOD UMFPACK)");
    settings = {};
    settings.preconditioner = "ssor";
    rejected(settings, "unknown preconditioner 'ssor'");
    settings = {};
    settings.tolerance = 0;
    rejected(settings, "tolerance");
    settings = {};
    settings.maxIter = 0;
    rejected(settings, "maxIter");

    // A direct solver ignores the preconditioner left at the struct's default.
    settings = {};
    settings.solver = "CHOLMOD";
    auto solver = LinearSolver::create("U", settings);
    EXPECT_EQ(solver->method(), "CHOLMOD");
    EXPECT_EQ(LinearSolver::create("U", LinearSolverSettings{})->method(), "CG+incompleteCholesky");
}

TEST(LinearSolver, SolveBeforeComputeIsAnError)
{
    auto solver = LinearSolver::create("p", LinearSolverSettings{});
    Eigen::VectorXd x;
    EXPECT_THROW(solver->solve(Eigen::VectorXd::Ones(4), x), Error);
}

TEST(LinearSolver, ReportLine)
{
    SolveReport report;
    report.system = "p";
    report.method = "CG+incompleteCholesky";
    report.iterations = 23;
    report.residual = 4.1e-9;
    report.converged = true;
    report.seconds = 0.010;
    report.computeSeconds = 0.002;
    EXPECT_EQ(report.str(), "p: CG+incompleteCholesky: 23 iterations, residual 4.1e-09, 0.012 s");
}

}  // namespace
}  // namespace spherule
