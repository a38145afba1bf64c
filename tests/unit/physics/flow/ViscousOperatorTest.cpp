// Consistency of the two viscous operators of SPEC.md section 2 on a perfect square lattice
// (rho = 1, mu = 1): applied to smooth divergence-free fields they must reproduce mu lap u
// (the grad-div part of the momentum-conserving form's limit lap u + 2 grad div u vanishes).
// The operator is applied through one explicit Viscosity step: (u* - u^n)/dt.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>

#include "physics/Simulation.hpp"
#include "physics/flow/Viscosity.hpp"

namespace spherule {
namespace {

constexpr double pi = 3.14159265358979323846;
template <int Dim>
using Field = std::function<Vec<Dim>(const Vec<Dim>&)>;

template <int Dim>
struct Lattice {
    std::ostringstream text;
    Log log{text};
    Simulation<Dim> sim;

    // n^Dim particles on the unit square (cube), periodic or not.
    Lattice(int n, KernelType kernel, double hByDx, bool periodic)
        : sim(".", PhysicsProperties{}, schemes(kernel, hByDx), 1.0 / n, log)
    {
        const double dx = 1.0 / n;
        sim.domain.min = Vec<Dim>::Zero();
        sim.domain.max = Vec<Dim>::Ones();
        sim.domain.periodic.fill(periodic);
        sim.registerStandardFields();
        std::size_t count = 1;
        for (int d = 0; d < Dim; ++d) count *= static_cast<std::size_t>(n);
        sim.particles.resize(count);
        for (std::size_t a = 0; a < count; ++a) {
            std::size_t rest = a;
            Vec<Dim> x;
            for (int d = Dim - 1; d >= 0; --d, rest /= n) x[d] = (static_cast<double>(rest % n) + 0.5) * dx;
            sim.particles.positions()[a] = x;
        }
        sim.particles[sim.fields.mass].assign(sim.particles.size(), std::pow(dx, Dim));
        sim.particles[sim.fields.density].assign(sim.particles.size(), 1.0);
        sim.updateNeighbours();
    }

    static SphSchemes schemes(KernelType kernel, double hByDx)
    {
        SphSchemes s;
        s.kernel = kernel;
        s.hByDx = hByDx;
        return s;
    }

    // (operator u)_a / m_a with mu = 1.
    std::vector<Vec<Dim>> apply(ViscousOperator op, const Field<Dim>& u, bool isotropy = false)
    {
        FlowSettings settings;
        settings.viscosity = ViscosityScheme::explicitEuler;
        settings.viscousOperator = op;
        settings.viscousIsotropy = isotropy;
        Viscosity<Dim> viscosity(settings);
        const std::size_t n = sim.particles.size();
        viscosity.update(sim, std::vector<double>(n, 1.0), std::vector<char>(n, 0));
        std::vector<Vec<Dim>> U(n), before(n);
        for (std::size_t a = 0; a < n; ++a) before[a] = U[a] = u(sim.particles.positions()[a]);
        viscosity.step(sim, U, before, 1.0);
        for (std::size_t a = 0; a < n; ++a) U[a] -= before[a];
        return U;
    }
};

// max_a |L(u)_a - lap u_a| / max_a |lap u_a| for u = amplitude * sin(2 pi k . x), u _|_ k.
double planeWaveError(Lattice<2>& lattice, ViscousOperator op, const Vec<2>& k)
{
    const Vec<2> direction = Vec<2>(-k.y(), k.x()).normalized();
    const Field<2> u = [&](const Vec<2>& x) -> Vec<2> { return direction * std::sin(2 * pi * k.dot(x)); };
    const auto L = lattice.apply(op, u);
    const double k2 = 4 * pi * pi * k.squaredNorm();
    double error = 0;
    for (std::size_t a = 0; a < L.size(); ++a)
        error = std::max(error, (L[a] + k2 * u(lattice.sim.particles.positions()[a])).norm());
    return error / k2;
}

// The two lattice directions that bound the square lattice's anisotropy: a shear wave along
// an axis and one along a diagonal (the Taylor-Green vortex's wave vectors are diagonal).
const Vec<2> axis(0, 1), diagonal(1, -1);

TEST(ViscousOperator, LaplacianFormConvergesWithResolution)
{
    double previous = INFINITY;
    for (int n : {25, 50, 100}) {
        Lattice<2> lattice(n, KernelType::quintic, 1.0, true);
        const double error = std::max(planeWaveError(lattice, ViscousOperator::laplacian, axis),
                                      planeWaveError(lattice, ViscousOperator::laplacian, diagonal));
        std::cout << "laplacian quintic h = dx, " << n << "^2: relative error " << error << "\n";
        EXPECT_LT(error, previous) << n;
        previous = error;
    }
    EXPECT_LT(previous, 0.005);
}

// The momentum-conserving form's lattice sums sample r_ab r_ab r_ab r_ab F_ab / r^2, which is
// not smooth at r = 0: at fixed h/dx its error is a lattice anisotropy that does not fall with
// dx (quintic h = dx: response x0.83 along an axis, x1.17 along a diagonal). Its isotropic
// part, the mean of the two, is the laplacian form's second moment exactly: this pins the
// prefactor 2(d+2) and the pair viscosity (a missing 1/2 or (d+2) would show as 0.5 or 2).
TEST(ViscousOperator, MomentumConservingIsotropicPartMatchesLaplacian)
{
    for (int n : {25, 50}) {
        Lattice<2> lattice(n, KernelType::quintic, 1.0, true);
        auto ratio = [&](const Vec<2>& k) {
            const Vec<2> direction = Vec<2>(-k.y(), k.x()).normalized();
            const Field<2> u = [&](const Vec<2>& x) -> Vec<2> { return direction * std::sin(2 * pi * k.dot(x)); };
            const auto conserving = lattice.apply(ViscousOperator::momentumConserving, u);
            const auto laplacian = lattice.apply(ViscousOperator::laplacian, u);
            double num = 0, den = 0;
            for (std::size_t a = 0; a < conserving.size(); ++a) {
                num += conserving[a].dot(laplacian[a]);
                den += laplacian[a].squaredNorm();
            }
            return num / den;
        };
        const double alongAxis = ratio(axis), alongDiagonal = ratio(diagonal);
        std::cout << "momentumConserving / laplacian, quintic h = dx, " << n << "^2: axis " << alongAxis
                  << ", diagonal " << alongDiagonal << ", mean " << 0.5 * (alongAxis + alongDiagonal) << "\n";
        EXPECT_NEAR(0.5 * (alongAxis + alongDiagonal), 1.0, 0.01) << n;
    }
}

// Consistency as h -> 0 with dx/h -> 0 (h ~ dx^(1/2)): the lattice anisotropy falls as
// (dx/h)^4, the truncation error as (k h)^2.
TEST(ViscousOperator, MomentumConservingConvergesAsSupportIsResolved)
{
    double previous = INFINITY;
    for (int n : {25, 50, 100}) {
        const double hByDx = std::sqrt(n / 25.0);
        Lattice<2> lattice(n, KernelType::quintic, hByDx, true);
        const double error = std::max(planeWaveError(lattice, ViscousOperator::momentumConserving, axis),
                                      planeWaveError(lattice, ViscousOperator::momentumConserving, diagonal));
        std::cout << "momentumConserving quintic h = " << hByDx << " dx, " << n << "^2 (h = " << hByDx / n
                  << "): relative error " << error << "\n";
        EXPECT_LT(error, previous) << n;
        previous = error;
    }
    EXPECT_LT(previous, 0.02);
}

// Rigid rotation: zero for every particle, truncated support included (SPEC.md section 2),
// with the isotropy weights too (they scale central pair forces); linear shear: zero wherever
// the support is full (lap u = 0, div u = 0), and with the weights where the neighbours'
// supports are full as well (their x_b enter w_ab).
TEST(ViscousOperator, MomentumConservingExactForRigidRotationAndLinearShear)
{
    Lattice<2> lattice(30, KernelType::quintic, 1.0, false);
    const double support = lattice.sim.kernel.support();
    const double scale = 1.0 / (lattice.sim.kernel.h() * lattice.sim.kernel.h());  // |u| / h^2
    for (bool isotropy : {false, true}) {
        const auto rotation = lattice.apply(
            ViscousOperator::momentumConserving, [](const Vec<2>& x) { return Vec<2>(-(x.y() - 0.5), x.x() - 0.5); },
            isotropy);
        const auto shear = lattice.apply(ViscousOperator::momentumConserving,
                                         [](const Vec<2>& x) { return Vec<2>(x.y(), 0.0); }, isotropy);
        const double margin = isotropy ? 2 * support : support;
        int interior = 0;
        for (std::size_t a = 0; a < rotation.size(); ++a) {
            EXPECT_LT(rotation[a].norm(), 1e-10 * scale) << a << " isotropy " << isotropy;
            const Vec<2>& x = lattice.sim.particles.positions()[a];
            if (x.minCoeff() > margin && x.maxCoeff() < 1 - margin) {
                ++interior;
                EXPECT_LT(shear[a].norm(), 1e-10 * scale) << a << " isotropy " << isotropy;
            }
        }
        EXPECT_GT(interior, 0);
    }
}

// The response to a shear wave u = e sin(2 pi k . x), e _|_ k, as a fraction of the continuum's
// -mu |2 pi k|^2 u (projected on u, over all particles).
template <int Dim>
double shearWaveResponse(Lattice<Dim>& lattice, const Vec<Dim>& k, const Vec<Dim>& direction, bool isotropy)
{
    const Field<Dim> u = [&](const Vec<Dim>& x) -> Vec<Dim> { return direction * std::sin(2 * pi * k.dot(x)); };
    const auto L = lattice.apply(ViscousOperator::momentumConserving, u, isotropy);
    const double k2 = 4 * pi * pi * k.squaredNorm();
    double num = 0, den = 0;
    for (std::size_t a = 0; a < L.size(); ++a) {
        const Vec<Dim> ua = u(lattice.sim.particles.positions()[a]);
        num -= L[a].dot(ua);
        den += k2 * ua.squaredNorm();
    }
    return num / den;
}

// SPEC.md section 2, eq. V1-V4: the isotropy weights remove the fourth-moment anisotropy at
// quintic h = dx. Measured (response / continuum): 2D 50^2 axis / diagonal 0.830 / 1.167 ->
// 0.999 / 0.999; 3D 30^3 axis / face / body diagonal 0.878 / 1.172 / 1.069 -> 0.997 / 0.995 /
// 0.990, the rest the (k h)^2 truncation (0.992 / 0.987 / 0.976 at 20^3).
TEST(ViscousOperator, IsotropyWeightsRemoveTheLatticeAnisotropy2D)
{
    Lattice<2> lattice(50, KernelType::quintic, 1.0, true);
    const Vec<2> diagonalShear = Vec<2>(1, 1).normalized();
    for (bool isotropy : {false, true}) {
        const double alongAxis = shearWaveResponse(lattice, axis, Vec<2>(1, 0), isotropy);
        const double alongDiagonal = shearWaveResponse(lattice, diagonal, diagonalShear, isotropy);
        std::cout << "momentumConserving quintic h = dx, 50^2, isotropy " << (isotropy ? "on" : "off")
                  << ": shear-wave response / continuum: axis " << alongAxis << ", diagonal " << alongDiagonal << "\n";
        if (isotropy) {
            EXPECT_NEAR(alongAxis, 1.0, 0.01);
            EXPECT_NEAR(alongDiagonal, 1.0, 0.01);
        } else {
            EXPECT_LT(alongAxis, 0.85);  // the anisotropy the weights are for
            EXPECT_GT(alongDiagonal, 1.15);
        }
    }
}

TEST(ViscousOperator, IsotropyWeightsRemoveTheLatticeAnisotropy3D)
{
    Lattice<3> lattice(30, KernelType::quintic, 1.0, true);
    const Vec<3> axis3(0, 0, 1), face(1, -1, 0), body(1, 1, 1);
    for (bool isotropy : {false, true}) {
        const double alongAxis = shearWaveResponse(lattice, axis3, Vec<3>(1, 0, 0), isotropy);
        const double alongFace = shearWaveResponse(lattice, face, Vec<3>(1, 1, 0).normalized(), isotropy);
        const double alongBody = shearWaveResponse(lattice, body, Vec<3>(1, -1, 0).normalized(), isotropy);
        std::cout << "momentumConserving quintic h = dx, 30^3, isotropy " << (isotropy ? "on" : "off")
                  << ": shear-wave response / continuum: axis " << alongAxis << ", face diagonal " << alongFace
                  << ", body diagonal " << alongBody << "\n";
        if (isotropy) {
            EXPECT_NEAR(alongAxis, 1.0, 0.015);
            EXPECT_NEAR(alongFace, 1.0, 0.015);
            EXPECT_NEAR(alongBody, 1.0, 0.015);
        } else {
            EXPECT_LT(alongAxis, 0.9);
            EXPECT_GT(alongFace, 1.1);
        }
    }
}

// The weights are symmetric in a, b (the average of x_a and x_b, phi even in n_ab): the
// operator stays symmetric (v . L u = u . L v in the mass norm, so the implicit matrix stays
// SPD) and its pair forces central and opposite (linear and angular momentum conserved),
// on a jittered lattice with free boundaries where every x_a differs.
TEST(ViscousOperator, IsotropyWeightsKeepTheOperatorSymmetricAndConservative)
{
    Lattice<2> lattice(24, KernelType::quintic, 1.0, false);
    auto& x = lattice.sim.particles.positions();
    const double dx = 1.0 / 24;
    for (std::size_t a = 0; a < x.size(); ++a)
        x[a] += 0.1 * dx * Vec<2>(std::sin(12.9898 * a), std::cos(78.233 * a));
    lattice.sim.updateNeighbours();
    const Field<2> u = [](const Vec<2>& p) -> Vec<2> { return Vec<2>(std::sin(7 * p.y() + 1), std::cos(5 * p.x() * p.y())); };
    const Field<2> v = [](const Vec<2>& p) -> Vec<2> { return Vec<2>(p.x() * p.x() - p.y(), std::sin(9 * p.x())); };
    const auto Lu = lattice.apply(ViscousOperator::momentumConserving, u, true);
    const auto Lv = lattice.apply(ViscousOperator::momentumConserving, v, true);
    const auto& m = lattice.sim.particles[lattice.sim.fields.mass];
    double vLu = 0, uLv = 0, scale = 0, angular = 0;
    Vec<2> momentum = Vec<2>::Zero();
    for (std::size_t a = 0; a < x.size(); ++a) {
        const Vec<2> force = m[a] * Lu[a];
        vLu += v(x[a]).dot(force);
        uLv += u(x[a]).dot(m[a] * Lv[a]);
        momentum += force;
        angular += x[a].x() * force.y() - x[a].y() * force.x();
        scale += force.norm();
    }
    EXPECT_LT(std::abs(vLu - uLv), 1e-12 * std::abs(vLu) + 1e-14 * scale);
    EXPECT_LT(momentum.norm(), 1e-12 * scale);
    EXPECT_LT(std::abs(angular), 1e-12 * scale);
    EXPECT_GT(scale, 0);
}

// Forward Euler takes the viscous term from u^n, not from u* = u^n + dt f: a force added before
// the step must pass through it unchanged. Here a particle-scale force (a checkerboard, the
// pair force's noise) on a smooth u^n: u** - u* must be the operator of u^n alone. Taken on u*,
// the checkerboard's part would come out multiplied by 1 + dt lambda, ~ -1 near the limit.
TEST(ViscousOperator, ExplicitStepAppliesTheOperatorToTheStartVelocity)
{
    Lattice<2> lattice(25, KernelType::quintic, 1.0, true);
    const Field<2> u = [](const Vec<2>& x) -> Vec<2> { return Vec<2>(std::sin(2 * pi * x.y()), 0.0); };
    for (ViscousOperator op : {ViscousOperator::laplacian, ViscousOperator::momentumConserving}) {
        const auto expected = lattice.apply(op, u);
        FlowSettings settings;
        settings.viscosity = ViscosityScheme::explicitEuler;
        settings.viscousOperator = op;
        Viscosity<2> viscosity(settings);
        const std::size_t n = lattice.sim.particles.size();
        viscosity.update(lattice.sim, std::vector<double>(n, 1.0), std::vector<char>(n, 0));
        const double dt = 0.5 * viscosity.gershgorinDeltaT();
        std::vector<Vec<2>> start(n), U(n), forced(n);
        double scale = 0;
        for (std::size_t a = 0; a < n; ++a) {
            start[a] = u(lattice.sim.particles.positions()[a]);
            const int i = static_cast<int>(a) / 25, j = static_cast<int>(a) % 25;
            forced[a] = U[a] = start[a] + Vec<2>((i + j) % 2 ? 0.1 : -0.1, 0.0);
            scale = std::max(scale, dt * expected[a].norm());
        }
        viscosity.step(lattice.sim, U, start, dt);
        double error = 0;
        for (std::size_t a = 0; a < n; ++a) error = std::max(error, (U[a] - forced[a] - dt * expected[a]).norm());
        EXPECT_LT(error, 1e-12 * (scale + 0.1)) << static_cast<int>(op);
        EXPECT_GT(scale, 1e-6);
    }
}


// SPEC.md section 6, rigid modes: a free body's implicit step keeps its linear and angular
// momentum exactly (the rigid part of u** is that of u*), however loose the solver and however
// large mu dt/(rho dx^2): here 1e9 (a polymer melt's) with CG at a relative tolerance of 1e-3,
// where the rigid modes' eigenvalue m/dt is 1e-9 of the others'. Without the deflation the
// solve would leave them wherever the Krylov iterations happened to stop.
TEST(ViscousOperator, ImplicitStepKeepsAFreeBodysMomentaInTheStokesRegime)
{
    Lattice<2> lattice(20, KernelType::quintic, 1.5, false);
    const std::size_t n = lattice.sim.particles.size();
    const double dx = 1.0 / 20;
    for (ViscousOperator op : {ViscousOperator::laplacian, ViscousOperator::momentumConserving}) {
        FlowSettings settings;
        settings.viscosity = ViscosityScheme::implicitEuler;
        settings.viscousOperator = op;
        settings.uSolver.tolerance = 1e-3;
        Viscosity<2> viscosity(settings);
        viscosity.update(lattice.sim, std::vector<double>(n, 1.0), std::vector<char>(n, 0));
        const double dt = 1e9 * dx * dx;  // mu dt/(rho dx^2) = 1e9 (mu = rho = 1)
        std::vector<Vec<2>> U(n), start(n);
        const auto& x = lattice.sim.particles.positions();
        const auto& m = lattice.sim.particles[lattice.sim.fields.mass];
        Vec<2> momentum = Vec<2>::Zero();
        double angular = 0, scale = 0;
        for (std::size_t a = 0; a < n; ++a) {
            // A drift, a spin and a particle-scale force: every kind of mode at once.
            const Vec<2> d = x[a] - Vec<2>(0.5, 0.5);
            U[a] = Vec<2>(0.3, -0.2) + 0.7 * Vec<2>(-d.y(), d.x()) + Vec<2>(std::sin(40.0 * x[a].x()), std::cos(37.0 * x[a].y()));
            start[a] = U[a];
            momentum += m[a] * U[a];
            angular += m[a] * (d.x() * U[a].y() - d.y() * U[a].x());
            scale += m[a] * U[a].norm();
        }
        viscosity.step(lattice.sim, U, start, dt);
        Vec<2> momentumAfter = Vec<2>::Zero();
        double angularAfter = 0;
        for (std::size_t a = 0; a < n; ++a) {
            const Vec<2> d = x[a] - Vec<2>(0.5, 0.5);
            momentumAfter += m[a] * U[a];
            angularAfter += m[a] * (d.x() * U[a].y() - d.y() * U[a].x());
        }
        EXPECT_LT((momentumAfter - momentum).norm(), 1e-12 * scale) << static_cast<int>(op);
        if (op == ViscousOperator::momentumConserving) {
            EXPECT_LT(std::abs(angularAfter - angular), 1e-12 * scale);
        }
        // The deformation is gone: in the Stokes limit the body moves rigidly after the step.
        double deformation = 0;
        const Vec<2> V = momentumAfter / (static_cast<double>(n) * m[0]);
        for (std::size_t a = 0; a < n; ++a) deformation = std::max(deformation, (U[a] - V).norm());
        EXPECT_LT(deformation, 1.0) << static_cast<int>(op);  // rigid motion only: |omega x d| <= 0.7 * 0.71
    }
}

}  // namespace
}  // namespace spherule
