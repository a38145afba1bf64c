#pragma once
// Internal to src/linearSolvers: the method tables, the per-method factories and the checks
// every method shares (finite input, true residual, diagnoses).
#include <memory>
#include <string>
#include <vector>

#include "linearSolvers/LinearSolver.hpp"

namespace spherule::detail {

const std::vector<std::string>& linearSolverNames();      // CG BiCGSTAB CHOLMOD UMFPACK
const std::vector<std::string>& preconditionerNames();    // jacobi incompleteCholesky ILUT amg none
bool isDirectSolver(const std::string& solver);
// The preconditioner taken when a dictionary names none.
std::string defaultPreconditioner(const std::string& solver);
// Why `preconditioner` cannot go with the iterative `solver`, or "" if it can.
std::string incompatibility(const std::string& solver, const std::string& preconditioner);

std::unique_ptr<LinearSolver> makeIterativeSolver(const std::string& systemName,
                                                  const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> makeCholmodSolver(const std::string& systemName,
                                                const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> makeUmfpackSolver(const std::string& systemName,
                                                const LinearSolverSettings& settings);

// "linear solver for p (CG+jacobi): " - the prefix of every diagnosis.
std::string diagnosisPrefix(const std::string& systemName, const std::string& method);

// Throws unless A is square, compressed and finite.
void checkMatrix(const SparseMatrix& A, const std::string& prefix);
// Throws unless b has n rows and is finite.
void checkVector(const Eigen::VectorXd& b, Eigen::Index n, const std::string& what,
                 const std::string& prefix);

// |b - A x| / bNorm, with `work` as the residual's storage (resized once, then reused).
double relativeResidual(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                        double bNorm, Eigen::VectorXd& work);

// What every solve() does first: the report's identity, the checks that compute() ran and
// that b is finite and of the matrix's size, and b = 0 answered by x = 0 (`done`).
struct SolveStart {
    SolveReport report;
    std::string prefix;  // diagnosisPrefix of this solver
    double bNorm = 0;
    bool done = false;
};
SolveStart startSolve(const std::string& systemName, const std::string& method, double computeSeconds,
                      const SparseMatrix* A, const Eigen::VectorXd& b, Eigen::VectorXd& x);
SolveStart startSolve(const std::string& systemName, const std::string& method, double computeSeconds,
                      Eigen::Index rows, const Eigen::VectorXd& b, Eigen::VectorXd& x);

// Three significant digits, for residuals and times in diagnoses and log lines.
std::string shortNumber(double value);

}  // namespace spherule::detail
