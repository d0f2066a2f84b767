#pragma once
// Time derivative schemes (OpenFOAM's ddtSchemes), written as one three-level formula
//     ddt(psi) = (c0 psi^{n+1} - c1 psi^n + c2 psi^{n-1}) / dt
// Euler: (1, 1, 0). backward (second order, variable step; Euler on the first step, when only one
// old level exists): c0 = 1 + dt/(dt + dt0), c2 = dt^2/(dt0 (dt + dt0)), c1 = c0 + c2.
// steadyState: no time derivative. CrankNicolson psi adds the previous step's derivative (below).
#include <array>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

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

/// OpenFOAM's CrankNicolson psi (psi in [0, 1]: 1 Crank-Nicolson, 0 Euler):
///     ddt(phi) = r (phi - phi0) - psi ddt0,   r = (1 + psi)/dt,
/// where ddt0, the derivative of the previous step, is updated once per step (the first time the
/// step asks for it) as  ddt0 = r0 (phi0 - phi00) - psi ddt0  with r0 = (1 + psi)/dt0. A quantity's
/// first step is Euler (r = 1/dt, ddt0 = 0) and its second takes r0 = 1/dt0, as OpenFOAM's
/// startTimeIndex logic. ddt0 is kept here per quantity, by OpenFOAM's name ("ddt0(U)"): a field's
/// cell values then its boundary values, or a flux's face values, flattened to scalars.
///
/// OpenFOAM v1912 differs in two ways, both found by matching pimpleFoam step by step, and followed
/// when ddtSchemes says `CrankNicolsonVariant OpenFOAM-v1912;` (the default, `consistent`, is the
/// scheme as written above):
///   - its ddt0 is updated at every use after the quantity's first step, not once per step (its
///     `evaluate` never marks the field as updated): the recurrence runs again in a second outer
///     corrector's momentum equation and in each pressure corrector's ddtCorr, and with psi = 1 it
///     then flips back and forth;
///   - a flux's ddt0 is zero on its first update (the old-old flux does not exist yet, and OpenFOAM
///     makes it as a copy of the old one when first asked for); a cell field's old-old level does.
enum class CrankNicolsonVariant { consistent, openfoam_v1912 };

/// Which old-old level an update of ddt0 sees (OpenFOAM v1912's flux: a copy of the old level on its first update).
enum class OldOldLevel { stored, made_on_first_use };

class CrankNicolson final : public DdtScheme {
public:
    explicit CrankNicolson(scalar psi) : psi_(psi) {}
    void set_variant(CrankNicolsonVariant v) { variant_ = v; }
    CrankNicolsonVariant variant() const { return variant_; }
    /// (c0, c1, c2) as if no quantity had been seen: a quantity's own are coefficient(name) below.
    std::array<scalar, 3> coefficients(const Time& time, int n_old) const override;
    int n_old_times() const override { return 2; }
    scalar psi() const { return psi_; }

    /// r dt for `name` in the current step: 1 on its first step, 1 + psi after.
    scalar coefficient(const std::string& name, const Time& time) const;
    /// ddt0 of `name`, updated for the current step from the old and old-old values (same layout).
    std::span<const scalar> old_derivative(const std::string& name, const Time& time, std::span<const scalar> old,
                                           std::span<const scalar> old_old, OldOldLevel level = OldOldLevel::stored) const;

    /// The kept derivatives, for the restart file, and their restoration: a restored quantity
    /// continues with 1 + psi at once (OpenFOAM's ddt0 read from a time directory).
    std::map<std::string, std::vector<scalar>> state() const;
    void restore(const std::string& name, std::vector<scalar> values, const Time& time) const;

private:
    struct Derivative {
        long start_index = 0;  ///< step index when first asked for (-2: restored)
        long updated_index = 0;
        std::vector<scalar> values;
    };
    Derivative& derivative(const std::string& name, const Time& time, std::size_t size) const;
    scalar psi_;
    CrankNicolsonVariant variant_ = CrankNicolsonVariant::consistent;
    mutable std::map<std::string, Derivative> derivatives_;
};

using DdtRegistry = Registry<DdtScheme, TokenCursor&>;

std::unique_ptr<DdtScheme> make_ddt(const DdtRegistry& r, TokenCursor& spec);

/// The Euler scheme, for equations that take it whatever fvSchemes says.
const DdtScheme& euler_ddt();

/// Registers Euler, backward, CrankNicolson, steadyState.
void register_ddt_schemes(DdtRegistry& r);

}  // namespace froude
