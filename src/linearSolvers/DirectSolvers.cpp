// SuiteSparse's sparse direct solvers through Eigen: CHOLMOD (supernodal Cholesky) for the
// symmetric positive definite systems, UMFPACK (multifrontal LU) for general ones. The
// symbolic analysis (fill-reducing ordering, elimination tree) runs only when the pattern
// changes; each compute() refactorises numerically; one factor serves every right-hand side
// (the three velocity components, SPEC.md section 6). CHOLMOD with reusePreconditioner N keeps
// a factor for up to N later matrices and solves them by CG preconditioned with it: particles
// move little in a step, so the old factor is nearly the new inverse and CG needs a few
// iterations instead of a numeric factorisation (SPEC.md section 5, the exact projection).
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "linearSolvers/LinearSolverDetail.hpp"

namespace spherule::detail {

namespace {

// Refinement steps x += A^-1 (b - A x) allowed when a solve misses the tolerance: one or
// two recover the round-off lost on an ill-conditioned matrix.
constexpr int maxRefinementSteps = 2;

// FNV-1a over the pattern arrays: catches a broken patternChanged = false promise, which
// would otherwise factorise with a stale symbolic analysis.
std::uint64_t patternHash(const SparseMatrix& A)
{
    std::uint64_t hash = 1469598103934665603ull;
    auto mix = [&hash](std::uint64_t value) {
        hash ^= value;
        hash *= 1099511628211ull;
    };
    mix(static_cast<std::uint64_t>(A.rows()));
    for (Eigen::Index j = 0; j <= A.outerSize(); ++j) mix(static_cast<std::uint64_t>(A.outerIndexPtr()[j]));
    for (Eigen::Index k = 0; k < A.nonZeros(); ++k) mix(static_cast<std::uint64_t>(A.innerIndexPtr()[k]));
    return hash;
}

// Eigen keeps the failure details protected; these expose them for the diagnosis.
class CholmodLLT : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
public:
    const cholmod_factor* factor() const { return m_cholmodFactor; }
};

class UmfpackLU : public Eigen::UmfPackLU<SparseMatrix> {
public:
    int status() const { return m_fact_errorCode; }  // of the last symbolic or numeric step
};

// What the two direct solvers share: pattern bookkeeping, checks, solve with refinement.
template <class Factorisation>
class DirectSolver : public LinearSolver {
public:
    DirectSolver(const std::string& systemName, const LinearSolverSettings& settings)
        : LinearSolver(systemName, settings)
    {
    }

    void compute(const SparseMatrix& A, bool patternChanged) final
    {
        const Stopwatch clock;
        const std::string prefix = diagnosisPrefix(systemName_, method());
        matrix_ = nullptr;  // no solve with a stale factor after a failed compute()
        checkMatrix(A, prefix);
        if (keepsFactorFor(A.rows())) {
            keepFactor([&A](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y.noalias() = A * x; },
                       [&A]() -> const SparseMatrix& { return A; });
            matrix_ = &A;
            computeSeconds_ = clock.seconds();
            return;
        }
        const std::uint64_t hash = patternHash(A);
        const bool analyse = patternChanged || !analysed_ || hash != patternHash_;
        if (analyse) {
            analysed_ = false;
            analysePattern(A, prefix);
            analysed_ = true;
            patternHash_ = hash;
        }
        factored_ = false;
        factorise(A, prefix);
        factored_ = true;
        factoredSize_ = A.rows();
        factorisationIterations_ = factorisationCostInIterations(A);
        reuses_ = 0;
        staleIterations_ = 0;
        lastStaleIterations_ = 0;
        matrix_ = &A;
        computeSeconds_ = clock.seconds();
    }

    // A kept factor is dropped at the next compute() once its last CG solve cost more than the
    // average step since the factorisation (the factorisation's flops, counted as CG iterations,
    // plus the iterations so far, over the solves): the rule that minimises the mean cost per
    // step while the iterations grow. Counted in iterations, not seconds, so that results do not
    // depend on the machine's load.
    bool keepsFactorFor(Eigen::Index rows) const final
    {
        const double averageCost = (factorisationIterations_ + staleIterations_) / (reuses_ + 1);
        return factored_ && rows == factoredSize_ && reuses_ < settings_.reusePreconditioner &&
               (reuses_ == 0 || lastStaleIterations_ <= averageCost);
    }

    void computeOperator(Eigen::Index rows, Operator apply, std::function<const SparseMatrix&()> assemble) final
    {
        if (!keepsFactorFor(rows)) {
            compute(assemble(), true);
            return;
        }
        const Stopwatch clock;
        matrix_ = nullptr;
        keepFactor(std::move(apply), std::move(assemble));
        computeSeconds_ = clock.seconds();
    }

    SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) final
    {
        const Stopwatch clock;
        SolveStart start = reuses_ > 0 ? startSolve(systemName_, method(), computeSeconds_, factoredSize_, b, x)
                                       : startSolve(systemName_, method(), computeSeconds_, matrix_, b, x);
        SolveReport& report = start.report;
        const std::string& prefix = start.prefix;
        const double bNorm = start.bNorm;
        if (start.done) {
            report.seconds = clock.seconds();
            return report;
        }
        if (reuses_ > 0) return solveWithKeptFactor(b, x, report, bNorm, clock);
        x = factorisation_.solve(b);
        report.iterations = 1;
        double residual = relativeResidual(*matrix_, b, x, bNorm, residualWork_);
        for (int step = 0; step < maxRefinementSteps && residual > settings_.tolerance &&
                           std::isfinite(residual);
             ++step) {
            correction_ = factorisation_.solve(residualWork_);
            x += correction_;
            ++report.iterations;
            residual = relativeResidual(*matrix_, b, x, bNorm, residualWork_);
        }
        report.residual = residual;
        report.converged = residual <= settings_.tolerance;
        report.seconds = clock.seconds();
        if (!report.converged)
            throw Error(prefix + "relative residual " + shortNumber(residual) + " after " +
                        std::to_string(report.iterations - 1) +
                        " refinement steps misses the tolerance " +
                        shortNumber(settings_.tolerance) +
                        ": the matrix is singular or very ill-conditioned");
        return report;
    }

protected:
    virtual void analysePattern(const SparseMatrix& A, const std::string& prefix) = 0;
    // CG on this matrix (apply_), preconditioned with the factor of an earlier one
    // (reusePreconditioner), from the caller's x; falls back to a fresh factorisation of the
    // assembled matrix when CG does not converge.
    SolveReport solveWithKeptFactor(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& report, double bNorm,
                                    const Stopwatch& clock)
    {
        // Beyond the factorisation's own cost a fresh factor is cheaper.
        const int maxIterations = std::clamp(static_cast<int>(factorisationIterations_), 1, settings_.maxIter);
        report.iterations = preconditionedCG(b, x, bNorm, maxIterations);
        apply_(x, residualWork_);
        residualWork_ = b - residualWork_;
        report.residual = residualWork_.norm() / bNorm;
        lastStaleIterations_ = report.iterations;
        staleIterations_ += report.iterations;
        if (!(report.residual <= settings_.tolerance)) {
            // The kept factor no longer fits this matrix: factorise it and solve directly.
            const SparseMatrix& A = assemble_();
            reuses_ = settings_.reusePreconditioner;
            compute(A, true);
            SolveReport direct = solve(b, x);
            direct.iterations += report.iterations;
            direct.seconds = clock.seconds();
            return direct;
        }
        report.converged = true;
        report.seconds = clock.seconds();
        return report;
    }

    // Preconditioned conjugate gradients (Hestenes & Stiefel 1952) with apply_ and the kept
    // factor, from x, until |b - A x| <= tolerance |b| by the recursive residual; returns the
    // iterations.
    int preconditionedCG(const Eigen::VectorXd& b, Eigen::VectorXd& x, double bNorm, int maxIterations)
    {
        const Eigen::Index n = b.size();
        if (x.size() != n) x.setZero(n);
        apply_(x, product_);
        residual_ = b - product_;
        const double target = settings_.tolerance * bNorm;
        if (residual_.norm() <= target) return 0;
        search_ = factorisation_.solve(residual_);
        double rz = residual_.dot(search_);
        int iteration = 0;
        while (iteration < maxIterations) {
            ++iteration;
            apply_(search_, product_);
            const double curvature = search_.dot(product_);
            if (!(curvature > 0)) break;  // not positive definite along the search: give up
            const double step = rz / curvature;
            x += step * search_;
            residual_ -= step * product_;
            if (residual_.norm() <= target) break;
            preconditioned_ = factorisation_.solve(residual_);
            const double rzNext = residual_.dot(preconditioned_);
            search_ = preconditioned_ + (rzNext / rz) * search_;
            rz = rzNext;
        }
        return iteration;
    }

    void keepFactor(Operator apply, std::function<const SparseMatrix&()> assemble)
    {
        apply_ = std::move(apply);
        assemble_ = std::move(assemble);
        ++reuses_;
    }

    virtual void factorise(const SparseMatrix& A, const std::string& prefix) = 0;
    // The last factorisation's cost in preconditioned CG iterations on A (reusePreconditioner).
    virtual double factorisationCostInIterations(const SparseMatrix& A) const = 0;

    Factorisation factorisation_;

private:
    const SparseMatrix* matrix_ = nullptr;  // the caller's A (see LinearSolver::compute)
    bool analysed_ = false;
    bool factored_ = false;  // factorisation_ holds a factor (of an earlier or this matrix)
    Eigen::Index factoredSize_ = 0;
    int reuses_ = 0;  // matrices since the factor was computed
    double factorisationIterations_ = 0;  // the factorisation's cost in CG iterations
    double staleIterations_ = 0;          // CG iterations with the kept factor so far
    int lastStaleIterations_ = 0;         // of the last solve with the kept factor
    Operator apply_;                                  // the kept-factor solves' A
    std::function<const SparseMatrix&()> assemble_;   // forms A for a fallback factorisation
    Eigen::VectorXd residual_, search_, product_, preconditioned_;  // CG's vectors
    std::uint64_t patternHash_ = 0;
    double computeSeconds_ = 0;
    Eigen::VectorXd residualWork_;
    Eigen::VectorXd correction_;
};

// Supernodal LL^T of the lower triangle (BLAS-3 on dense supernodes).
class CholmodSolver final : public DirectSolver<CholmodLLT> {
public:
    CholmodSolver(const std::string& systemName, const LinearSolverSettings& settings)
        : DirectSolver(systemName, settings)
    {
        // Failures are diagnosed here, in the project's error format; keep CHOLMOD quiet.
        factorisation_.cholmod().print = 0;
    }

private:
    void analysePattern(const SparseMatrix& A, const std::string& prefix) override
    {
        factorisation_.analyzePattern(A);
        if (factorisation_.factor() == nullptr || factorisation_.cholmod().status < CHOLMOD_OK)
            throw Error(prefix + "symbolic analysis failed (CHOLMOD status " +
                        std::to_string(factorisation_.cholmod().status) +
                        (factorisation_.cholmod().status == CHOLMOD_OUT_OF_MEMORY ? ": out of memory" : "") +
                        ")");
    }

    void factorise(const SparseMatrix& A, const std::string& prefix) override
    {
        factorisation_.factorize(A);
        const int status = factorisation_.cholmod().status;
        if (status == CHOLMOD_NOT_POSDEF || factorisation_.info() != Eigen::Success) {
            std::string message = prefix + "the matrix is not positive definite";
            if (status == CHOLMOD_NOT_POSDEF)
                message += " (the Cholesky factorisation broke down at column " +
                           std::to_string(factorisation_.factor()->minor) + " of " +
                           std::to_string(A.rows()) + ")";
            message += "; CHOLMOD and CG need a symmetric positive definite matrix: check the "
                       "assembly (sign, diagonal, free-surface term), or use a non-symmetric "
                       "method (UMFPACK or BiCGSTAB)";
            throw Error(message);
        }
        if (status < CHOLMOD_OK)
            throw Error(prefix + "numeric factorisation failed (CHOLMOD status " +
                        std::to_string(status) +
                        (status == CHOLMOD_OUT_OF_MEMORY ? ": out of memory" : "") + ")");
    }

    // CHOLMOD's flop count of the analysed factorisation against one CG iteration: two
    // triangular solves with L (2 lnz multiply-adds each) and the product with A.
    double factorisationCostInIterations(const SparseMatrix& A) const override
    {
        auto& common = const_cast<CholmodLLT&>(factorisation_).cholmod();
        return common.fl / (4.0 * common.lnz + 2.0 * static_cast<double>(A.nonZeros()));
    }
};

class UmfpackSolver final : public DirectSolver<UmfpackLU> {
public:
    using DirectSolver::DirectSolver;

private:
    void analysePattern(const SparseMatrix& A, const std::string& prefix) override
    {
        factorisation_.analyzePattern(A);
        if (factorisation_.info() != Eigen::Success)
            throw Error(prefix + "symbolic analysis failed (UMFPACK status " +
                        std::to_string(factorisation_.status()) + ")");
    }

    void factorise(const SparseMatrix& A, const std::string& prefix) override
    {
        factorisation_.factorize(A);
        if (factorisation_.info() == Eigen::Success) return;
        const int status = factorisation_.status();
        if (status == UMFPACK_WARNING_singular_matrix)
            throw Error(prefix + "the matrix is singular (a zero pivot in the LU factorisation): "
                                 "check the assembly; a closed domain without free surface needs "
                                 "a pressure reference (pRef)");
        throw Error(prefix + "numeric factorisation failed (UMFPACK status " + std::to_string(status) +
                    (status == UMFPACK_ERROR_out_of_memory ? ": out of memory" : "") + ")");
    }

    // Never asked: UMFPACK keeps no factor (its reusePreconditioner is an input error).
    double factorisationCostInIterations(const SparseMatrix&) const override { return 0; }
};

}  // namespace

std::unique_ptr<LinearSolver> makeCholmodSolver(const std::string& systemName,
                                                const LinearSolverSettings& settings)
{
    return std::make_unique<CholmodSolver>(systemName, settings);
}

std::unique_ptr<LinearSolver> makeUmfpackSolver(const std::string& systemName,
                                                const LinearSolverSettings& settings)
{
    return std::make_unique<UmfpackSolver>(systemName, settings);
}

}  // namespace spherule::detail
