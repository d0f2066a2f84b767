#pragma once
// Face interpolation (OpenFOAM's surfaceInterpolationScheme): the value on an internal face is
//     phi_f = w phi_P + (1 - w) phi_N  (+ an explicit correction for corrected schemes),
// P the owner, N the neighbour; upwind-biased schemes take the face flux to choose the upwind
// cell. Boundary faces take the boundary condition's values, except on coupled (processor)
// patches, whose faces are interpolated as internal faces with the cell across them. The weights
// go into implicit matrices (fvm::div), the correction into their source.
#include <memory>
#include <span>
#include <vector>

#include "froude/core/bc/coupled.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

class FvContext;

template <class T>
class InterpolationScheme {
public:
    virtual ~InterpolationScheme() = default;
    /// Owner weight w of every internal face.
    virtual std::vector<scalar> weights(const VolField<T>& vf) const = 0;
    virtual bool corrected() const { return false; }
    /// Explicit correction of every internal face value (empty unless corrected()); a scheme that
    /// handles coupled patches returns every face when vf has some (their faces corrected as
    /// internal faces, other boundary faces zero).
    virtual std::vector<T> correction(const VolField<T>&) const { return {}; }
    /// True if the scheme interpolates across coupled (processor) patches as across internal faces.
    /// The limited and corrected schemes would need the gradient across the patch: not yet.
    virtual bool handles_coupled() const { return false; }
    /// Owner weights on the faces of a coupled patch (schemes that handle them).
    virtual std::vector<scalar> coupled_weights(const VolField<T>& vf, const CoupledBoundary<T>& bc) const;
};

extern template class InterpolationScheme<scalar>;
extern template class InterpolationScheme<Vec3>;

/// Factory arguments: the discretisation, the face flux (empty for schemes that need none; all
/// faces), the rest of the scheme specification after its name.
template <class T>
using InterpolationRegistry = Registry<InterpolationScheme<T>, const FvContext&, std::span<const scalar>, TokenCursor&>;

/// Builds the scheme named next in `spec` (InputError listing the schemes otherwise); an
/// upwind-biased scheme without a flux is an error, and so is, on a mesh with processor patches,
/// a scheme that does not handle them.
template <class T>
std::unique_ptr<InterpolationScheme<T>> make_interpolation(const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec);

/// First-order upwind by `flux` (all faces), for code that fixes its scheme (MULES' predictor).
template <class T>
std::unique_ptr<InterpolationScheme<T>> make_upwind(std::span<const scalar> flux);

/// Face values of `vf` on every face: interpolated on internal and coupled faces, the BC's values on
/// other boundary faces (zero on empty patches).
template <class T>
std::vector<T> interpolate(const VolField<T>& vf, const InterpolationScheme<T>& scheme);

/// Registers linear, upwind, linearUpwind, limitedLinear, limitedLinear01, vanLeer, skewCorrected.
template <class T>
void register_interpolation_schemes(InterpolationRegistry<T>& r);

}  // namespace froude
