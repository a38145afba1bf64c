#include "physics/flow/PressureProjection.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace spherule {

template <int Dim>
PressureProjection<Dim>::PressureProjection(const FlowSettings& settings)
    : settings_(settings), solver_(LinearSolver::create("p", settings.pSolver))
{
}

template <int Dim>
std::size_t PressureProjection<Dim>::referenceParticle(const Simulation<Dim>& sim) const
{
    if (!settings_.pRef) return 0;
    Vec<Dim> point;
    for (int d = 0; d < Dim; ++d) point[d] = settings_.pRef->point[d];
    const auto& x = sim.particles.positions();
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < x.size(); ++a) {
        const double d2 = sim.domain.separation(x[a], point).squaredNorm();
        if (d2 < bestDistance) {
            bestDistance = d2;
            best = a;
        }
    }
    return best;
}

template <int Dim>
void PressureProjection<Dim>::subtractPressureGradient(const Simulation<Dim>& sim, std::vector<Vec<Dim>>& U,
                                                       const std::vector<double>& p, double dt,
                                                       const std::vector<char>& fixed)
{
    Stopwatch watch;
    if (settings_.gradientCorrection) computeCorrection(sim);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < U.size(); ++a)
        if (!fixed[a]) U[a] -= dt * symmetricGradient(sim, a, p);
    correctSeconds_ += watch.seconds();
}

template <int Dim>
void PressureProjection<Dim>::project(const Simulation<Dim>& sim, std::vector<Vec<Dim>>& U, std::vector<double>& p,
                                      double dt, const std::vector<char>& fixed, const std::vector<double>& mu)
{
    Stopwatch watch;
    const auto& nl = sim.neighbours;
    const auto& V = sim.volume;
    const auto& m = sim.particles[sim.fields.mass];
    const auto& rho = sim.particles[sim.fields.density];
    const auto& deficiency = sim.freeSurface.gatedDeficiency();
    const std::size_t n = U.size();
    divergence_.resize(n);
    surface_.resize(n);

    // SPEC.md section 2: div(u**)_a; section 3: d_a = (2/rho_a) gated deficiency.
    // With gradientCorrection: tr(sum_b V_b (u_b - u_a) grad W^T L_a) = sum_b V_b (u_b - u_a) . L_a^T grad W.
    if (settings_.gradientCorrection) computeCorrection(sim);
    referenceShepard_ = nullptr;
    if (settings_.densityInvariance > 0)
        if (const auto field = sim.particles.findScalar("shepard0")) referenceShepard_ = &sim.particles[*field];
    double surfaceSum = 0, maxDivergence = 0;
#pragma omp parallel for schedule(static) reduction(+ : surfaceSum) reduction(max : maxDivergence)
    for (std::size_t a = 0; a < n; ++a) {
        double div = 0;
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            div += m[b] * (U[b] - U[a]).dot(correctedGradient(a, nl.gradW[q]));
        }
        divergence_[a] = div / rho[a];
        surface_[a] = 2.0 / rho[a] * deficiency[a];
        surfaceSum += V[a] * surface_[a];
        maxDivergence = std::max(maxDivergence, std::abs(divergence_[a]));
    }
    maxDivergence_ = maxDivergence;
    closed_ = !(surfaceSum > 0);
    const std::size_t pinned = closed_ ? referenceParticle(sim) : n;

    // The pinned particle only zeroes values; the exact projection's pattern depends on it.
    const bool patternChanged = matrix_.build(nl.offset, nl.neighbour, 1) ||
                                (settings_.projection == ProjectionScheme::exact && pinned != lastPinned_);
    lastPinned_ = pinned;
    double* values = matrix_.values();
    rhs_.resize(static_cast<Eigen::Index>(n));
    x_.resize(static_cast<Eigen::Index>(n));
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        double diagonal = V[a] * surface_[a];
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            const double w = V[a] * V[b] * 4.0 / (rho[a] + rho[b]) * nl.F[q];  // <= 0
            diagonal -= w;
            values[matrix_.pairSlot(q, 0, 0)] = (a == pinned || static_cast<std::size_t>(b) == pinned) ? 0.0 : w;
        }
        values[matrix_.diagonalSlot(a, 0, 0)] = diagonal;
        rhs_[a] = -V[a] * (divergence_[a] - targetDivergence(sim, a, dt)) / dt;
        x_[a] = settings_.incrementalPressure ? 0.0 : p[a];
    }
    if (closed_) {
        // Project the right-hand side onto the range of the singular matrix (orthogonal to
        // the constants), then pin the reference particle to 0; the gauge is set below.
        const double mean = rhs_.mean();
        rhs_.array() -= mean;
        rhs_[pinned] = 0;
        x_.array() -= x_[pinned];
    }
    if (settings_.projection == ProjectionScheme::exact) assembleExact(sim, U, dt, pinned);
    assemblySeconds_ += watch.seconds();

    watch.restart();
    solver_->compute(settings_.projection == ProjectionScheme::exact ? exactMatrix_ : matrix_.matrix(), patternChanged);
    computeSeconds_ += watch.seconds();
    watch.restart();
    report_ = solver_->solve(rhs_, x_);
    solveSeconds_ += watch.seconds();
    ++solves_;
    iterations_ += report_.iterations;

    watch.restart();
    double shift = 0;
    // The exact projection's p is defined by G p itself (G of a constant is not zero on a
    // disordered lattice): any shift would undo the projection.
    // The gauge acts on the whole pressure: with incrementalPressure, p^n + increment.
    const bool incremental = settings_.incrementalPressure;
    if (closed_ && settings_.projection == ProjectionScheme::approximate) {
        if (settings_.pRef) {
            shift = settings_.pRef->value - x_[pinned] - (incremental ? p[pinned] : 0.0);
        } else {
            // Background pressure: the smallest pressure is zero, so every pair of the
            // symmetric gradient repels (a negative p_a + p_b attracts: tensile instability).
            double smallest = std::numeric_limits<double>::infinity();
            for (std::size_t a = 0; a < n; ++a) smallest = std::min(smallest, x_[a] + (incremental ? p[a] : 0.0));
            shift = -smallest;
        }
    }
    increment_.resize(n);
    // Rotational form (Guermond, Minev & Shen 2006, eq. 3.17): p^{n+1} = p^n + dp - mu div(u**).
    // The velocity is corrected with dp alone; the viscous term keeps the pressure consistent
    // with the viscous stress, which the standard update's splitting error leaves out.
    const bool rotational = incremental && settings_.rotationalPressure;
    for (std::size_t a = 0; a < n; ++a) {
        increment_[a] = x_[a] + shift;
        p[a] = incremental ? p[a] + increment_[a] - (rotational ? mu[a] * divergence_[a] : 0.0) : increment_[a];
    }

    // u^{n+1} = u** - dt (grad p / rho)_a, symmetric gradient of the gauge pressure (paper eq. 5);
    // with incrementalPressure of the increment (u** already carries -dt grad p^n / rho).
    // artificialStress eps: Monaghan 2000, eq. 4.5 with n = 4: where p < 0 (a free rotating
    // body is under tension everywhere) the symmetric gradient attracts pairs and the lattice
    // clumps; the pair term m_b (R_a + R_b) (W_ab / W(dx))^4 grad_a W_ab, R_a = eps |p_a| / rho_a^2
    // for p_a < 0, repels close pairs. Central and pairwise: momenta are conserved.
    const double stress = settings_.artificialStress;
    const double inverseWdx = stress > 0 ? 1.0 / sim.kernel.W(sim.dx) : 0.0;
    correction_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        Vec<Dim> g = symmetricGradient(sim, a, increment_);
        if (stress > 0) {
            const double pa = p[a] / (rho[a] * rho[a]);
            const double Ra = pa < 0 ? -stress * pa : 0.0;
            for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
                const int b = nl.neighbour[q];
                const double pb = p[b] / (rho[b] * rho[b]);
                const double R = Ra + (pb < 0 ? -stress * pb : 0.0);
                const double f = nl.W[q] * inverseWdx;
                g += m[b] * R * (f * f) * (f * f) * nl.gradW[q];
            }
        }
        correction_[a] = g;
    }
    for (std::size_t a = 0; a < n; ++a) U[a] = fixed[a] ? Vec<Dim>::Zero() : Vec<Dim>(U[a] - dt * correction_[a]);
    correctSeconds_ += watch.seconds();
}

template <int Dim>
void PressureProjection<Dim>::pressureGradient(const Simulation<Dim>& sim, const std::vector<double>& p,
                                               std::vector<Vec<Dim>>& gradient) const
{
    const auto& rho = sim.particles[sim.fields.density];
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < p.size(); ++a) gradient[a] = rho[a] * symmetricGradient(sim, a, p);
}

// Kernel-gradient correction (Bonet & Lok 1999; SPEC.md section 5): M_a = sum_b V_b (r_b - r_a)
// grad_a W_ab^T, L_a = M_a^-1, so that sum_b V_b (f_b - f_a) L_a^T grad W is exact for a linear f
// on any particle arrangement. A near-singular M (a particle with few neighbours) keeps L = I.
template <int Dim>
void PressureProjection<Dim>::computeCorrection(const Simulation<Dim>& sim)
{
    const auto& nl = sim.neighbours;
    const auto& V = sim.volume;
    const std::size_t n = nl.particles();
    kernelCorrection_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        Matrix M = Matrix::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q)
            M -= V[nl.neighbour[q]] * nl.rab[q] * nl.gradW[q].transpose();
        const double det = M.determinant();
        kernelCorrection_[a] = det > 1e-3 ? Matrix(M.inverse()) : Matrix(Matrix::Identity());
    }
}

// Exact projection (SPEC.md section 5): with G the symmetric pressure gradient as a matrix
// ((G p)_a = sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab) and M = diag(m), solve
// G^T M G p = G^T M u** / dt, so that u^{n+1} = u** - dt G p is the M-orthogonal projection:
// G^T M u^{n+1} = 0, which for uniform rho is V_a div(u^{n+1})_a = 0 to solver tolerance (the
// SPH divergence is the negative M-adjoint of G). The approximate PPE's Laplacian differs
// from div(grad) on a distorted lattice, and that residual divergence grows with the
// distortion. The free surface enters through G's truncated sums (gauge p0 = 0). A closed
// domain pins one particle as the approximate path does.
template <int Dim>
void PressureProjection<Dim>::assembleExact(const Simulation<Dim>& sim, const std::vector<Vec<Dim>>& U, double dt,
                                             std::size_t pinned)
{
    const auto& nl = sim.neighbours;
    const auto& m = sim.particles[sim.fields.mass];
    const auto& rho = sim.particles[sim.fields.density];
    const auto& V = sim.volume;
    const std::size_t n = U.size();
    triplets_.clear();
    triplets_.reserve(static_cast<std::size_t>(Dim) * (nl.pairs() + n));
    for (std::size_t a = 0; a < n; ++a) {
        // Rows scaled by sqrt(m_a): B = M^(1/2) G, B^T B = G^T M G.
        const double scale = std::sqrt(m[a]);
        Vec<Dim> diagonal = Vec<Dim>::Zero();
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            diagonal += m[b] / (rho[a] * rho[a]) * correctedGradient(a, nl.gradW[q]);
            if (static_cast<std::size_t>(b) == pinned) continue;
            const Vec<Dim> entry = scale * m[b] / (rho[b] * rho[b]) * correctedGradient(b, nl.gradW[q]);
            for (int d = 0; d < Dim; ++d)
                triplets_.emplace_back(static_cast<int>(a) * Dim + d, b, entry[d]);
        }
        if (a == pinned) continue;
        for (int d = 0; d < Dim; ++d)
            triplets_.emplace_back(static_cast<int>(a) * Dim + d, static_cast<int>(a), scale * diagonal[d]);
    }
    const auto rows = static_cast<Eigen::Index>(n) * Dim, columns = static_cast<Eigen::Index>(n);
    scaledGradient_.resize(rows, columns);
    scaledGradient_.setFromTriplets(triplets_.begin(), triplets_.end());
    exactMatrix_ = SparseMatrix(scaledGradient_.transpose()) * scaledGradient_;
    // Checkerboard pressure modes have G p = 0 (they do not move anything): a relative
    // 1e-10 of the diagonal keeps the preconditioner's factorisation defined.
    double maxDiagonal = 0;
    for (Eigen::Index i = 0; i < columns; ++i) maxDiagonal = std::max(maxDiagonal, exactMatrix_.coeff(i, i));
    for (Eigen::Index i = 0; i < columns; ++i) exactMatrix_.coeffRef(i, i) += 1e-10 * maxDiagonal;
    const auto pin = static_cast<Eigen::Index>(pinned);
    if (pinned < n) exactMatrix_.coeffRef(pin, pin) = maxDiagonal;
    exactMatrix_.makeCompressed();
    scaledVelocity_.resize(rows);
    for (std::size_t a = 0; a < n; ++a)
        for (int d = 0; d < Dim; ++d)
            scaledVelocity_[static_cast<Eigen::Index>(a) * Dim + d] = std::sqrt(m[a]) * U[a][d] / dt;
    rhs_ = scaledGradient_.transpose() * scaledVelocity_;
    if (settings_.densityInvariance > 0)
        for (std::size_t a = 0; a < n; ++a) rhs_[static_cast<Eigen::Index>(a)] += V[a] * targetDivergence(sim, a, dt) / dt;
    if (pinned < n) rhs_[pin] = 0;
}

template class PressureProjection<2>;
template class PressureProjection<3>;

}  // namespace spherule
