#pragma once
// The fourth-moment isotropy correction of the momentum-conserving viscous operator (SPEC.md
// section 2, eq. V1-V4): the pair coefficient t_ab is multiplied by
//   w_ab = 1 + (x_a + x_b)/2 . phi(n_ab),  n_ab = r_ab/r,
// phi = (1, Y_4m) the constant and the degree-4 harmonics of the direction (2D: 2, 3D: 9),
// each of mean square 1 over the circle / sphere. x_a makes particle a's degree-4 moment
// sum_b t_ab w r^4 Y_4m vanish and keeps its trace sum_b t_ab w r^4 (the viscosity) as it was.
#include <Eigen/Cholesky>
#include <cmath>

#include "core/Types.hpp"

namespace spherule {

template <int Dim>
struct IsotropyBasis;

template <>
struct IsotropyBasis<2> {
    static constexpr int size = 3;
    using Vector = Eigen::Matrix<double, size, 1>;
    // 1, sqrt2 cos 4theta, sqrt2 sin 4theta of r_ab (|r_ab| = r > 0).
    static Vector at(const Vec<2>& rab, double r)
    {
        const double x = rab.x() / r, y = rab.y() / r;
        const double x2 = x * x, y2 = y * y;
        return Vector(1.0, std::sqrt(2.0) * (x2 * x2 - 6 * x2 * y2 + y2 * y2), std::sqrt(2.0) * 4 * x * y * (x2 - y2));
    }
};

template <>
struct IsotropyBasis<3> {
    static constexpr int size = 10;
    using Vector = Eigen::Matrix<double, size, 1>;
    // 1 and the real spherical harmonics Y_4m times sqrt(4 pi), m = 0, 1, -1, ..., 4, -4.
    static Vector at(const Vec<3>& rab, double r)
    {
        const double x = rab.x() / r, y = rab.y() / r, z = rab.z() / r;
        const double x2 = x * x, y2 = y * y, z2 = z * z;
        const double s5 = std::sqrt(5.0), s10 = std::sqrt(10.0), s35 = std::sqrt(35.0), s70 = std::sqrt(70.0);
        Vector phi;
        phi << 1.0, 0.375 * (35 * z2 * z2 - 30 * z2 + 3), 0.75 * s10 * x * z * (7 * z2 - 3),
            0.75 * s10 * y * z * (7 * z2 - 3), 0.75 * s5 * (x2 - y2) * (7 * z2 - 1), 1.5 * s5 * x * y * (7 * z2 - 1),
            0.75 * s70 * x * z * (x2 - 3 * y2), 0.75 * s70 * y * z * (3 * x2 - y2),
            0.375 * s35 * (x2 * x2 - 6 * x2 * y2 + y2 * y2), 1.5 * s35 * x * y * (x2 - y2);
        return phi;
    }
};

// Accumulates one particle's Gram matrix A = sum_b omega_b phi phi^T, omega_b = -t_ab r^4 >= 0
// (eq. V3), and solves for its x_a (eq. V4).
template <int Dim>
class IsotropyGram {
public:
    using Basis = IsotropyBasis<Dim>;
    using Vector = typename Basis::Vector;
    using Matrix = Eigen::Matrix<double, Basis::size, Basis::size>;

    void add(const Vec<Dim>& rab, double r, double coefficient)
    {
        const Vector phi = Basis::at(rab, r);
        gram_.noalias() += (-coefficient * r * r * r * r) * phi * phi.transpose();
    }

    // A x = (0, -A_m0): the degree-4 moments of the weighted sum vanish (rows m), its trace is
    // kept (row 0). Zero where A is singular (too few directions to correct).
    Vector solve() const
    {
        Vector rhs = -gram_.col(0);
        rhs(0) = 0;
        const Eigen::LLT<Matrix> llt(gram_);
        if (gram_(0, 0) <= 0 || llt.info() != Eigen::Success) return Vector::Zero();
        const Vector x = llt.solve(rhs);
        return x.allFinite() ? x : Vector::Zero();
    }

private:
    Matrix gram_ = Matrix::Zero();
};

}  // namespace spherule
