#pragma once
// Time derivative schemes (OpenFOAM's ddtSchemes), written as one three-level formula
//     ddt(psi) = (c0 psi^{n+1} - c1 psi^n + c2 psi^{n-1}) / dt
// Euler: (1, 1, 0). backward (second order, variable step; Euler on the first step, when only one
// old level exists): c0 = 1 + dt/(dt + dt0), c2 = dt^2/(dt0 (dt + dt0)), c1 = c0 + c2.
// steadyState: no time derivative.
#include <array>
#include <memory>

#include "froude/core/io/time.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

class DdtScheme {
public:
    virtual ~DdtScheme() = default;
    /// (c0, c1, c2) for the current step; `n_old` is the number of old levels the field holds.
    virtual std::array<scalar, 3> coefficients(const Time& time, int n_old) const = 0;
    /// Old-time levels the scheme uses.
    virtual int n_old_times() const = 0;
    virtual bool is_steady() const { return false; }
};

using DdtRegistry = Registry<DdtScheme, TokenCursor&>;

std::unique_ptr<DdtScheme> make_ddt(const DdtRegistry& r, TokenCursor& spec);

/// Registers Euler, backward, steadyState.
void register_ddt_schemes(DdtRegistry& r);

}  // namespace froude
