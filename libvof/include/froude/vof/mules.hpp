#pragma once
// MULES: Weller's multidimensional universal limiter for explicit solution (OpenFOAM's MULES and
// CMULES), reusable by any bounded scalar psi transported as
//     d(psi)/dt + div(F) = Su + Sp psi,     psi in [psi_min, psi_max].
// The face flux F = F_BD + lambda F_corr blends a bounded low-order flux F_BD (upwind) with a
// high-order correction; the limiter finds lambda in [0, 1] per face, a Zalesak-type iteration
// (n_limiter_iter passes) over the cells' allowed inflow and outflow of correction: a cell may
// rise to the largest of its own and its neighbours' values (boundary values on fixed-value
// patches, the global bounds beside other walls) and fall to the smallest, never past the global
// bounds. Explicit form: psi^{n+1} from psi^n and F. Semi-implicit form (correct): psi already
// holds an implicit bounded solution (Euler upwind), and the limited correction is added to it.
// A final pass guarantees the global bounds to 1e-10 of their range (the iterations alone can
// leave cells slightly outside). Coupled (processor) patch faces are limited as internal faces,
// with the cells across.
// Density is one (phase fractions); Euler time stepping.
#include <span>
#include <vector>

#include "froude/core/bc/boundary_condition.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude::mules {

/// The limiter's keys of a solver dictionary (fvSolution `"alpha.water.*"`).
struct Controls {
    int n_limiter_iter = 3;      ///< nLimiterIter
    scalar smooth_limiter = 0;   ///< smoothLimiter: blends the local bounds towards the cell's own value
    scalar extrema_coeff = 0;    ///< extremaCoeff: widens the local bounds by this fraction of the global range
    /// Reads the keys (InputError for out-of-range values), defaults as OpenFOAM's.
    static Controls from_dict(const Dict& d);
};

struct Bounds {
    scalar min = 0;
    scalar max = 1;
};

/// Source terms per unit volume, per cell; empty spans are zero.
struct Sources {
    std::span<const scalar> Su;
    std::span<const scalar> Sp;
};

/// lambda on every face (1 on faces that need no limit). `base` is the cell value the update
/// starts from (psi^n explicit, the implicit solution for the correction), `phi_bd` the bounded
/// flux on all faces (empty: none, the correction form), `phi_corr` the correction on all faces.
/// Non-coupled boundary faces are limited where `phi_outflow` (all faces; empty: never) is
/// positive (outlets).
std::vector<scalar> limiter(const FvContext& fv, const VolField<scalar>& psi, std::span<const scalar> base,
                            std::span<const scalar> phi_bd, std::span<const scalar> phi_corr, std::span<const scalar> phi_outflow,
                            const Sources& sources, Bounds bounds, const Controls& controls);

/// Explicit MULES (OpenFOAM's MULES::explicitSolve): phi_psi holds the high-order flux of psi on
/// all faces and returns the limited one, F_BD + lambda (phi_psi - F_BD) with F_BD the upwind flux
/// of psi by `phi` (the boundary faces keep phi_psi); then psi = (psi0/dt + Su - div F)/(1/dt - Sp).
void explicit_solve(const FvContext& fv, VolField<scalar>& psi, std::span<const scalar> psi0, std::span<const scalar> phi,
                    std::vector<scalar>& phi_psi, const Sources& sources, Bounds bounds, const Controls& controls, const BcContext& ctx);

/// Semi-implicit correction (OpenFOAM's CMULES correct): psi holds the bounded predictor,
/// phi_corr the correction flux (all faces), phi_total the full high-order flux (for the outlet
/// test). phi_corr is limited in place and added: psi += dt (Su + Sp psi_new - div phi_corr).
void correct(const FvContext& fv, VolField<scalar>& psi, std::span<const scalar> phi_total, std::vector<scalar>& phi_corr,
             const Sources& sources, Bounds bounds, const Controls& controls, const BcContext& ctx);

}  // namespace froude::mules
