#pragma once
// What the two-phase conditions take from their update context, with an error naming the
// condition's key when the solver does not provide it (private to libvof).
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "froude/core/bc/boundary_condition.hpp"
#include "froude/core/field/vol_field.hpp"

namespace froude::vof_bc {

/// The field named by `params[key]` (default `fallback`) from the context, e.g. alpha.water.
inline const VolField<scalar>& named_field(const BcContext& ctx, const Dict& params, const char* key, const std::string& fallback) {
    const std::string name = params.get_or<std::string>(key, fallback);
    const VolField<scalar>* f = ctx.scalar_field ? ctx.scalar_field(name) : nullptr;
    if (!f) {
        const Entry* e = params.find(key);
        (e ? *e : params.at("type")).fail("the solver has no field '" + name + "' for this condition", "a field of the two-phase solver (alpha.<phase1>)");
    }
    return *f;
}

/// rho and gh on the faces of the patch of `bc`, or an error naming the condition's type.
template <class T>
std::pair<std::span<const scalar>, std::span<const scalar>> rho_and_gh(const BcContext& ctx, const BoundaryCondition<T>& bc, const Dict& params) {
    const auto gh = ctx.patch_ghf(bc.patch());
    if (!ctx.rho || gh.size() != bc.size()) {
        params.at("type").fail(bc.type() + " needs the density and gravity of a two-phase solver", "froude vof (or a fixedValue / totalPressure condition)");
    }
    return {ctx.rho->boundary(static_cast<std::size_t>(bc.patch_index())).values(), gh};
}

/// The phase fraction named by `alpha` on the faces of bc's patch, clipped to [0, 1], and the
/// wetted area sum(alpha |S_f|) over the whole patch (all processes); an error naming the
/// condition when no face is wet (`purpose`: what the water was needed for).
template <class T>
std::pair<std::vector<scalar>, scalar> wetted_part(const BcContext& ctx, const BoundaryCondition<T>& bc, const PolyMesh& mesh,
                                                   const Dict& params, const std::string& purpose) {
    const auto alpha_b = named_field(ctx, params, "alpha", "").boundary(static_cast<std::size_t>(bc.patch_index())).values();
    const auto start = static_cast<std::size_t>(bc.patch().start);
    std::vector<scalar> alpha(bc.size());
    scalar wetted = 0;
    for (std::size_t i = 0; i < alpha.size(); ++i) {
        alpha[i] = std::clamp(alpha_b[i], 0.0, 1.0);
        wetted += alpha[i] * mesh.face_mag_areas()[start + i];
    }
    wetted = ctx.sum(wetted);
    if (!(wetted > 0)) {
        params.at("type").fail("no water on patch '" + bc.patch().name + "' " + purpose + " (the phase fraction is 0 on every face)",
                               "a patch that starts (partly) wetted, e.g. by setFields");
    }
    return {std::move(alpha), wetted};
}

}  // namespace froude::vof_bc
