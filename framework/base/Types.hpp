#pragma once
// Basic numeric types shared by every part of the framework.
#include <Eigen/Core>
#include <cstdint>
#include <limits>

namespace pecm {

// A D-dimensional vector (D = 1, 2, 3), the type of positions and velocities.
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

using Index = std::int32_t;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace pecm
