#pragma once
// Interpolation weights of a receptor point from a donor stencil (the donor cell and its face
// neighbours), as fvSchemes' oversetInterpolation { method ...; } names them:
//   inverseDistance  w_i ~ 1/|x - x_i| (OpenFOAM's; bounded, first order; a donor centre on the
//                    point takes all the weight)
//   leastSquares     the value at x of the linear least-squares fit through the stencil (weights
//                    1/|x - x_i|^2), so exact for linear fields (second order); in a flat stencil
//                    (2-D) the unresolved direction drops out of the fit.
// Both sum to one.
#include <span>
#include <string>
#include <vector>

#include "froude/core/types.hpp"

namespace froude::overset {

enum class WeightMethod { inverse_distance, least_squares };

/// OpenFOAM's names (cellVolumeWeight is computed as inverseDistance, and the log says so).
WeightMethod weight_method(const std::string& name);

std::vector<scalar> interpolation_weights(WeightMethod method, const Vec3& x, std::span<const Vec3> donor_centres);

}  // namespace froude::overset
