#pragma once
// Surface-normal gradient schemes (OpenFOAM's snGradSchemes, also the last word of a laplacian
// scheme). With d = C_N - C_P and n = S_f/|S_f| on an internal face,
//     orthogonal   (phi_N - phi_P) / |d|
//     uncorrected  (phi_N - phi_P) * dc,  dc = 1 / max(n . d, 0.05 |d|)   (non-orthogonal deltas)
//     corrected    uncorrected + k . (grad phi)_f,  k = n - dc d          (explicit correction)
//     limited psi  corrected with the correction limited to psi/(1-psi) of the uncorrected part
//                  (psi = 0: uncorrected, psi = 1: corrected); also `limited corrected psi`.
#include "froude/core/io/token_cursor.hpp"

namespace froude {

struct SnGradScheme {
    enum class Kind { orthogonal, uncorrected, corrected, limited };
    Kind kind = Kind::corrected;
    scalar psi = 1;  ///< limiter coefficient of `limited`

    bool uses_non_orthogonal_deltas() const { return kind != Kind::orthogonal; }
    bool corrected() const { return kind == Kind::corrected || (kind == Kind::limited && psi > 0); }
    /// Reads `orthogonal`, `uncorrected`, `corrected`, `limited psi` or `limited corrected psi`.
    static SnGradScheme read(TokenCursor& spec);
};

}  // namespace froude
