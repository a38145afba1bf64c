#include "physics/flow/PressureProjection.hpp"

#include <cmath>
#include <limits>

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
void PressureProjection<Dim>::project(const Simulation<Dim>& sim, std::vector<Vec<Dim>>& U, std::vector<double>& p,
                                      double dt, const std::vector<char>& fixed)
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
    double surfaceSum = 0, maxDivergence = 0;
#pragma omp parallel for schedule(static) reduction(+ : surfaceSum) reduction(max : maxDivergence)
    for (std::size_t a = 0; a < n; ++a) {
        double div = 0;
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            div += m[b] * (U[b] - U[a]).dot(nl.gradW[q]);
        }
        divergence_[a] = div / rho[a];
        surface_[a] = 2.0 / rho[a] * deficiency[a];
        surfaceSum += V[a] * surface_[a];
        maxDivergence = std::max(maxDivergence, std::abs(divergence_[a]));
    }
    maxDivergence_ = maxDivergence;
    closed_ = !(surfaceSum > 0);
    const std::size_t pinned = closed_ ? referenceParticle(sim) : n;

    matrix_.build(nl.offset, nl.neighbour, 1);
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
        rhs_[a] = -V[a] * divergence_[a] / dt;
        x_[a] = p[a];
    }
    if (closed_) {
        // Project the right-hand side onto the range of the singular matrix (orthogonal to
        // the constants), then pin the reference particle to 0; the gauge is set below.
        const double mean = rhs_.mean();
        rhs_.array() -= mean;
        rhs_[pinned] = 0;
        x_.array() -= x_[pinned];
    }
    assemblySeconds_ += watch.seconds();

    watch.restart();
    solver_->compute(matrix_.matrix(), true);
    computeSeconds_ += watch.seconds();
    watch.restart();
    report_ = solver_->solve(rhs_, x_);
    solveSeconds_ += watch.seconds();
    ++solves_;
    iterations_ += report_.iterations;

    watch.restart();
    double shift = 0;
    if (closed_) {
        if (settings_.pRef) {
            shift = settings_.pRef->value - x_[pinned];
        } else {
            // Background pressure: the smallest pressure is zero, so every pair of the
            // symmetric gradient repels (a negative p_a + p_b attracts: tensile instability).
            shift = -x_.minCoeff();
        }
    }
    for (std::size_t a = 0; a < n; ++a) p[a] = x_[a] + shift;

    // u^{n+1} = u** - dt (grad p / rho)_a, symmetric gradient of the gauge pressure (paper eq. 5).
    correction_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        Vec<Dim> g = Vec<Dim>::Zero();
        const double pa = p[a] / (rho[a] * rho[a]);
        for (auto q = nl.offset[a]; q < nl.offset[a + 1]; ++q) {
            const int b = nl.neighbour[q];
            g += m[b] * (pa + p[b] / (rho[b] * rho[b])) * nl.gradW[q];
        }
        correction_[a] = g;
    }
    for (std::size_t a = 0; a < n; ++a) U[a] = fixed[a] ? Vec<Dim>::Zero() : Vec<Dim>(U[a] - dt * correction_[a]);
    correctSeconds_ += watch.seconds();
}

template class PressureProjection<2>;
template class PressureProjection<3>;

}  // namespace spherule
