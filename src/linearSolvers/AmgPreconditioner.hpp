#pragma once
// hypre's BoomerAMG (classical algebraic multigrid) as an Eigen preconditioner: one V-cycle
// per application. Its iteration count with CG stays near constant as N grows, where
// incomplete Cholesky's grows like N^(1/2) in 2D (bench/linearSolvers). Internal to
// src/linearSolvers; hypre's headers stay in the .cpp.
#include <Eigen/Core>
#include <memory>

#include "linearSolvers/LinearSolver.hpp"

namespace spherule::detail {

class AmgPreconditioner {
public:
    using StorageIndex = int;
    enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

    AmgPreconditioner();
    ~AmgPreconditioner();
    AmgPreconditioner(const AmgPreconditioner&) = delete;
    AmgPreconditioner& operator=(const AmgPreconditioner&) = delete;

    // The hierarchy depends on the values (strength of connection), so analyzePattern only
    // records the size and factorize builds everything.
    // Eigen passes a Ref to the solver's compressed column-major matrix.
    template <class Matrix>
    AmgPreconditioner& analyzePattern(const Matrix& A)
    {
        size_ = A.rows();
        info_ = Eigen::Success;
        return *this;
    }
    template <class Matrix>
    AmgPreconditioner& factorize(const Matrix& A)
    {
        setup(A.rows(), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr());
        return *this;
    }
    template <class Matrix>
    AmgPreconditioner& compute(const Matrix& A)
    {
        return analyzePattern(A).factorize(A);
    }

    // z = M^-1 r: one V-cycle from a zero guess (a fixed linear, symmetric operator for a
    // symmetric A, as CG needs).
    Eigen::VectorXd solve(const Eigen::VectorXd& r) const;

    Eigen::ComputationInfo info() const { return info_; }
    Eigen::Index rows() const { return size_; }
    Eigen::Index cols() const { return size_; }

private:
    // Columns of the compressed matrix given to hypre as rows: A^T, which is A for the
    // symmetric systems and what Eigen's CG with Lower|Upper multiplies by.
    void setup(Eigen::Index size, const int* outer, const int* inner, const double* values);

    struct Hypre;  // hypre's matrix, vectors and solver
    std::unique_ptr<Hypre> hypre_;
    Eigen::Index size_ = 0;
    Eigen::ComputationInfo info_ = Eigen::Success;
};

}  // namespace spherule::detail
