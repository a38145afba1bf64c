#pragma once
// Model systems for the linear solvers: a lattice Laplacian with SPH-like pair weights on an
// n^Dim box, the Dirichlet condition as the free-surface deficiency term (SPEC.md section 3:
// neighbours missing outside the box still count on the diagonal), plus a diagonal shift
// (the 1/dt of backward Euler) and an optional upwind convection term that breaks symmetry.
// Shared by tests/unit/linearSolvers and bench/linearSolvers.
#include <Eigen/SparseCore>
#include <array>
#include <cmath>
#include <vector>

namespace spherule::testing {

struct LatticeSystemOptions {
    int dimension = 2;
    int cellsPerSide = 50;
    // Pairs within `radius` cells; 1 gives the 5-point (2D) or 7-point (3D) stencil.
    double radius = 1;
    double shift = 0;       // added to every diagonal entry
    double convection = 0;  // upwind first derivative along x: non-symmetric when > 0
};

// Pair weight of cell offset distance r (in cells): positive, decreasing, zero at the edge
// of the support, like -F_ab of a Wendland kernel; 1 for the nearest neighbours of the
// radius-1 stencil so that it is the classical 5/7-point Laplacian.
inline double latticePairWeight(double r, double radius)
{
    if (radius <= 1) return 1;
    const double q = r / (radius + 1);
    return std::pow(1 - q, 4) * (4 * q + 1);
}

inline Eigen::SparseMatrix<double> latticeLaplacian(const LatticeSystemOptions& options)
{
    const int n = options.cellsPerSide;
    const int d = options.dimension;
    const int reach = static_cast<int>(std::floor(options.radius + 1e-9));
    struct Offset { std::array<int, 3> step; double weight; };
    std::vector<Offset> offsets;
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = (d == 3 ? -reach : 0); k <= (d == 3 ? reach : 0); ++k) {
                const double r = std::sqrt(double(i * i + j * j + k * k));
                if (r == 0 || r > options.radius + 1e-9) continue;
                offsets.push_back({{i, j, k}, latticePairWeight(r, options.radius)});
            }
    const long size = d == 3 ? long(n) * n * n : long(n) * n;
    auto index = [n](int i, int j, int k) { return (long(k) * n + j) * n + i; };
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(size_t(size) * (offsets.size() + 1));
    for (int k = 0; k < (d == 3 ? n : 1); ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const long row = index(i, j, k);
                double diagonal = options.shift;
                for (const Offset& offset : offsets) {
                    diagonal += offset.weight;  // inside or missing: the Dirichlet-like term
                    const int ni = i + offset.step[0], nj = j + offset.step[1], nk = k + offset.step[2];
                    if (ni < 0 || nj < 0 || nk < 0 || ni >= n || nj >= n || nk >= (d == 3 ? n : 1)) continue;
                    entries.emplace_back(row, index(ni, nj, nk), -offset.weight);
                }
                if (options.convection > 0 && i > 0) {  // upwind d/dx, flow along +x
                    entries.emplace_back(row, index(i - 1, j, k), -options.convection);
                    diagonal += options.convection;
                } else if (options.convection > 0) {
                    diagonal += options.convection;
                }
                entries.emplace_back(row, row, diagonal);
            }
    Eigen::SparseMatrix<double> A(size, size);
    A.setFromTriplets(entries.begin(), entries.end());
    A.makeCompressed();
    return A;
}

// A smooth manufactured solution with some structure at every scale the solvers see.
inline Eigen::VectorXd manufacturedSolution(Eigen::Index size)
{
    Eigen::VectorXd x(size);
    for (Eigen::Index i = 0; i < size; ++i)
        x[i] = 1 + std::sin(0.013 * double(i)) + 0.5 * std::cos(0.37 * double(i));
    return x;
}

}  // namespace spherule::testing
