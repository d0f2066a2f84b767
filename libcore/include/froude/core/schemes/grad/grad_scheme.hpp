#pragma once
// Cell gradients (OpenFOAM's gradSchemes): Gauss <interpolation> (Green-Gauss with face values
// from an interpolation scheme), leastSquares (distance-weighted least squares, exact for linear
// fields in interior cells of any mesh; at a boundary face OpenFOAM's normal distance is used, so
// there only where the face is orthogonal), and the limiters cellLimited / cellMDLimited <scheme> <k>. The gradient of
// a scalar is a vector, of a vector a tensor with G_ij = d u_j / d x_i (OpenFOAM's convention).
#include <memory>
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

class FvContext;

template <class T>
class GradScheme {
public:
    virtual ~GradScheme() = default;
    /// The gradient in every cell.
    virtual std::vector<grad_t<T>> grad(const VolField<T>& vf) const = 0;
};

template <class T>
using GradRegistry = Registry<GradScheme<T>, const FvContext&, TokenCursor&>;

/// Builds the gradient scheme named next in `spec`.
template <class T>
std::unique_ptr<GradScheme<T>> make_grad(const FvContext& fv, TokenCursor& spec);

/// The leastSquares scheme itself (for corrections that need a gradient exact for linear fields).
template <class T>
std::unique_ptr<GradScheme<T>> make_least_squares_grad(const FvContext& fv);

/// Registers Gauss, leastSquares, cellLimited, cellMDLimited.
template <class T>
void register_grad_schemes(GradRegistry<T>& r);

}  // namespace froude
