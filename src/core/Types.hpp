#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace spherule {

using Scalar = double;
using Index = std::int64_t;  // particle ids and counts that may exceed 2^31

// Geometry vectors: fixed-size Eigen vectors, Dim = 2 or 3.
template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

}  // namespace spherule
