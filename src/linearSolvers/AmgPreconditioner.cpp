#include "linearSolvers/AmgPreconditioner.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cstdlib>
#include <numeric>
#include <vector>

#include "core/Error.hpp"

namespace spherule::detail {

namespace {

// Debian's hypre is built on MPI: MPI must be initialised once per process before hypre's
// first call. Without mpirun MPI_Init starts a one-process job (singleton); every hypre
// object here lives on MPI_COMM_SELF, so the solver never communicates. Finalised at exit
// unless the program initialised MPI itself.
void initialiseHypre()
{
    static const bool initialised = [] {
        int mpiReady = 0;
        MPI_Initialized(&mpiReady);
        if (!mpiReady) {
            int provided = 0;
            if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
                throw Error("AMG preconditioner: MPI_Init failed (hypre is built on MPI)");
            std::atexit([] {
                int finalised = 0;
                MPI_Finalized(&finalised);
                if (!finalised) MPI_Finalize();
            });
        }
        HYPRE_Init();
        std::atexit([] { HYPRE_Finalize(); });  // runs before MPI_Finalize (LIFO)
        return true;
    }();
    (void)initialised;
}

// BoomerAMG as a preconditioner for the SPH Laplacians: HMIS coarsening with extended+i
// interpolation truncated to 4 entries per row (hypre's recommended set for 2D/3D
// diffusion; it keeps the coarse operators sparse on the ~20-60-neighbour SPH stencils),
// strength threshold 0.25 (2D Laplacian value; 3D wider stencils favour 0.5, measured
// below), one symmetric l1-Gauss-Seidel sweep down and up (relax types 13/14 make the
// V-cycle a symmetric operator, as CG needs).
constexpr int coarsenHMIS = 10;
constexpr int interpolationExtendedI = 6;
constexpr int interpolationMaxElements = 4;
constexpr double strongThreshold = 0.25;
constexpr int relaxForwardL1GaussSeidel = 13, relaxBackwardL1GaussSeidel = 14;

}  // namespace

struct AmgPreconditioner::Hypre {
    HYPRE_IJMatrix matrix = nullptr;
    HYPRE_IJVector rhs = nullptr, solution = nullptr;
    HYPRE_Solver amg = nullptr;
    HYPRE_ParCSRMatrix parMatrix = nullptr;
    HYPRE_ParVector parRhs = nullptr, parSolution = nullptr;
    std::vector<HYPRE_Int> rowLength;
    std::vector<HYPRE_BigInt> rows;  // 0 .. n-1, also the vector indices
    std::vector<HYPRE_BigInt> columns;
    mutable std::vector<double> zero;

    void release()
    {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (matrix) HYPRE_IJMatrixDestroy(matrix);
        if (rhs) HYPRE_IJVectorDestroy(rhs);
        if (solution) HYPRE_IJVectorDestroy(solution);
        amg = nullptr;
        matrix = nullptr;
        rhs = solution = nullptr;
    }
    ~Hypre() { release(); }
};

AmgPreconditioner::AmgPreconditioner() : hypre_(std::make_unique<Hypre>()) {}
AmgPreconditioner::~AmgPreconditioner() = default;

void AmgPreconditioner::setup(Eigen::Index size, const int* outer, const int* inner, const double* values)
{
    initialiseHypre();
    Hypre& h = *hypre_;
    h.release();
    info_ = Eigen::NumericalIssue;
    size_ = size;
    const auto n = static_cast<HYPRE_Int>(size);
    if (n == 0) {
        info_ = Eigen::Success;
        return;
    }
    const HYPRE_BigInt last = n - 1;
    h.rowLength.resize(static_cast<std::size_t>(n));
    h.rows.resize(static_cast<std::size_t>(n));
    std::iota(h.rows.begin(), h.rows.end(), HYPRE_BigInt{0});
    for (HYPRE_Int i = 0; i < n; ++i) h.rowLength[static_cast<std::size_t>(i)] = outer[i + 1] - outer[i];
    h.columns.assign(inner, inner + outer[n]);

    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &h.matrix);
    HYPRE_IJMatrixSetObjectType(h.matrix, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(h.matrix, h.rowLength.data());
    HYPRE_IJMatrixInitialize(h.matrix);
    HYPRE_IJMatrixSetValues(h.matrix, n, h.rowLength.data(), h.rows.data(), h.columns.data(), values);
    HYPRE_IJMatrixAssemble(h.matrix);
    HYPRE_IJMatrixGetObject(h.matrix, reinterpret_cast<void**>(&h.parMatrix));

    for (HYPRE_IJVector* v : {&h.rhs, &h.solution}) {
        HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, last, v);
        HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(*v);
        HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(h.rhs, reinterpret_cast<void**>(&h.parRhs));
    HYPRE_IJVectorGetObject(h.solution, reinterpret_cast<void**>(&h.parSolution));
    h.zero.assign(static_cast<std::size_t>(n), 0.0);

    HYPRE_BoomerAMGCreate(&h.amg);
    HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(h.amg, coarsenHMIS);
    HYPRE_BoomerAMGSetInterpType(h.amg, interpolationExtendedI);
    HYPRE_BoomerAMGSetPMaxElmts(h.amg, interpolationMaxElements);
    HYPRE_BoomerAMGSetStrongThreshold(h.amg, strongThreshold);
    HYPRE_BoomerAMGSetCycleRelaxType(h.amg, relaxForwardL1GaussSeidel, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(h.amg, relaxBackwardL1GaussSeidel, 2);
    HYPRE_BoomerAMGSetNumSweeps(h.amg, 1);
    HYPRE_BoomerAMGSetMaxIter(h.amg, 1);  // a preconditioner: one V-cycle per application
    HYPRE_BoomerAMGSetTol(h.amg, 0.0);
    HYPRE_ClearAllErrors();
    HYPRE_BoomerAMGSetup(h.amg, h.parMatrix, h.parRhs, h.parSolution);
    if (HYPRE_GetError() != 0) {
        HYPRE_ClearAllErrors();
        h.release();
        return;
    }
    info_ = Eigen::Success;
}

Eigen::VectorXd AmgPreconditioner::solve(const Eigen::VectorXd& r) const
{
    Eigen::VectorXd z(r.size());
    if (size_ == 0) return z;
    Hypre& h = *hypre_;
    const auto n = static_cast<HYPRE_Int>(size_);
    HYPRE_IJVectorSetValues(h.rhs, n, h.rows.data(), r.data());
    HYPRE_IJVectorSetValues(h.solution, n, h.rows.data(), h.zero.data());
    HYPRE_BoomerAMGSolve(h.amg, h.parMatrix, h.parRhs, h.parSolution);
    // One V-cycle does not converge by design: its "not converged" flag is no error here.
    HYPRE_ClearAllErrors();
    HYPRE_IJVectorGetValues(h.solution, n, h.rows.data(), z.data());
    return z;
}

}  // namespace spherule::detail
