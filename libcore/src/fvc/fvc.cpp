#include "froude/core/fvc/fvc.hpp"

#include <algorithm>
#include <cmath>

#include "../schemes/ddt/old_levels.hpp"
#include "froude/core/field/calculated_field.hpp"
#include "froude/core/schemes/scheme_stream.hpp"
#include "froude/core/schemes/sn_grad_scheme.hpp"

namespace froude::fvc {


template <class T>
std::vector<T> interpolate(const FvContext& fv, const VolField<T>& vf, const std::string& key) {
    return froude::interpolate(vf, *fv.interpolation_scheme<T>(key));
}

std::vector<scalar> flux(const FvContext& fv, const VolField<Vec3>& U, const std::string& key) {
    const auto Uf = interpolate(fv, U, key);
    const auto Sf = fv.mesh().face_areas();
    std::vector<scalar> phi(Uf.size());
    for (std::size_t f = 0; f < phi.size(); ++f) phi[f] = dot(Sf[f], Uf[f]);
    for (const Patch& p : fv.mesh().patches()) {
        if (FvContext::is_empty(p)) std::fill(phi.begin() + p.start, phi.begin() + p.start + p.size, 0.0);
    }
    return phi;
}

std::vector<scalar> div(const FvContext& fv, std::span<const scalar> phi) {
    const PolyMesh& mesh = fv.mesh();
    std::vector<scalar> d(static_cast<std::size_t>(mesh.n_cells()), 0.0);
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) {
        d[static_cast<std::size_t>(own[f])] += phi[f];
        d[static_cast<std::size_t>(nei[f])] -= phi[f];
    }
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) continue;
        for (auto f = static_cast<std::size_t>(p.start); f < static_cast<std::size_t>(p.start + p.size); ++f) d[static_cast<std::size_t>(own[f])] += phi[f];
    }
    const auto V = mesh.cell_volumes();
    for (std::size_t c = 0; c < d.size(); ++c) d[c] /= V[c];
    return d;
}

std::vector<scalar> surface_sum_mag(const FvContext& fv, std::span<const scalar> phi) {
    const PolyMesh& mesh = fv.mesh();
    std::vector<scalar> s(static_cast<std::size_t>(mesh.n_cells()), 0.0);
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) {
        s[static_cast<std::size_t>(own[f])] += std::abs(phi[f]);
        s[static_cast<std::size_t>(nei[f])] += std::abs(phi[f]);
    }
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) continue;
        for (auto f = static_cast<std::size_t>(p.start); f < static_cast<std::size_t>(p.start + p.size); ++f) s[static_cast<std::size_t>(own[f])] += std::abs(phi[f]);
    }
    return s;
}

template <class T>
std::vector<grad_t<T>> grad(const FvContext& fv, const VolField<T>& vf, const std::string& key) {
    return fv.grad_scheme<T>(key).grad(vf);
}

template <class T>
std::vector<T> sn_grad(const FvContext& fv, const VolField<T>& vf, const std::string& key) {
    const Entry& e = fv.schemes().lookup(SchemeSection::snGrad, key);
    TokenCursor spec(e.tokens(), e);
    const SnGradScheme sn = SnGradScheme::read(spec);
    spec.expect_end();
    const PolyMesh& mesh = fv.mesh();
    std::vector<T> s(static_cast<std::size_t>(mesh.n_faces()));
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto dc = sn.uses_non_orthogonal_deltas() ? fv.non_orth_delta_coeffs() : fv.delta_coeffs();
    const auto c = vf.cells();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) s[f] = dc[f] * (c[static_cast<std::size_t>(nei[f])] - c[static_cast<std::size_t>(own[f])]);
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        if (const CoupledBoundary<T>* cb = vf.boundary(p).coupled()) {
            const auto v = cb->sn_grad(c, sn.uses_non_orthogonal_deltas());
            std::copy(v.begin(), v.end(), s.begin() + patch.start);
            continue;
        }
        const auto b = vf.boundary(p).sn_grad(c);
        std::copy(b.begin(), b.end(), s.begin() + patch.start);
    }
    if (sn.corrected()) {
        const auto corr = sn_grad_correction(fv, vf, sn, dc);  // internal faces, and coupled ones if any
        for (std::size_t f = 0; f < corr.size(); ++f) s[f] += corr[f];
    }
    return s;
}

template <class T>
std::vector<T> sn_grad_correction(const FvContext& fv, const VolField<T>& vf, const SnGradScheme& scheme,
                                  std::span<const scalar> delta_coeffs) {
    const PolyMesh& mesh = fv.mesh();
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto g = grad(fv, vf, "grad(" + vf.name() + ")");
    const auto k = fv.non_orth_correction_vectors();
    const auto w = mesh.weights();
    const auto c = vf.cells();
    const bool coupled = vf.has_coupled_patches();
    std::vector<T> corr(static_cast<std::size_t>(coupled ? mesh.n_faces() : mesh.n_internal_faces()));
    auto limit = [&](T& cf, const T& uncorrected_sn_grad) {
        if (scheme.kind != SnGradScheme::Kind::limited) return;
        const scalar uncorrected = mag(uncorrected_sn_grad);
        cf *= std::min(scheme.psi * uncorrected / ((1 - scheme.psi) * mag(cf) + 1e-15), 1.0);
    };
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) {
        const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
        corr[f] = dot(k[f], w[f] * g[P] + (1 - w[f]) * g[N]);
        limit(corr[f], delta_coeffs[f] * (c[N] - c[P]));
    }
    if (!coupled) return corr;
    // Coupled faces as internal ones, with the gradient and value across them.
    const bool non_orth = scheme.uses_non_orthogonal_deltas();
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        const CoupledBoundary<T>* cb = vf.boundary(p).coupled();
        if (!cb) continue;
        const auto gN = cb->across(std::span<const grad_t<T>>(g));
        const auto sn = cb->sn_grad(c, non_orth);
        const auto kc = cb->correction_vectors();
        const auto wc = cb->weights();
        const auto start = static_cast<std::size_t>(cb->patch().start);
        for (std::size_t i = 0; i < gN.size(); ++i) {
            const std::size_t f = start + i;
            corr[f] = dot(kc[i], wc[i] * g[static_cast<std::size_t>(own[f])] + (1 - wc[i]) * gN[i]);
            limit(corr[f], sn[i]);
        }
    }
    return corr;
}

namespace {

/// Internal-face values of a field laid out as old time level `old_level` of U (cell values; boundary
/// values per patch from `boundary`), interpolated by the scheme `dotInterpolate(S,U_0)` (level 2:
/// U_0_0) as OpenFOAM's ddtCorr does (so that a skew-corrected flux(HbyA) meets a skew-corrected
/// old flux).
template <class Boundary>
std::vector<Vec3> old_level_faces(const FvContext& fv, const VolField<Vec3>& U, int old_level, std::span<const Vec3> cells, Boundary&& boundary) {
    std::string name = U.name();
    for (int l = 0; l < old_level; ++l) name += "_0";
    VolField<Vec3> level = calculated_field<Vec3>(name, fv.mesh(), std::vector<Vec3>(cells.begin(), cells.end()));
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        if (!FvContext::is_empty(fv.mesh().patches()[p])) level.boundary(p).restore_values(boundary(p));
    }
    return interpolate(fv, level, "dotInterpolate(S," + name + ")");
}

/// OpenFOAM's ddtCouplingCoeff: 1 - min(|phi^n - S_f . U^n_f| / (|phi^n| + small), 1), from the
/// one-level difference for every scheme.
scalar ddt_coupling(scalar phi0, scalar one_level_corr) {
    return 1 - std::min(std::abs(one_level_corr) / (std::abs(phi0) + 1e-15), 1.0);
}

/// CrankNicolson's ddtCorr: beta [ (r phi0 + psi dphidt0) - S_f . (r U0 + psi ddt0)_f ], with the
/// kept derivatives of U (cells and boundary values) and phi (faces), beta as for the other schemes.
std::vector<scalar> ddt_corr_crank_nicolson(const FvContext& fv, const CrankNicolson& cn, const VolField<Vec3>& U,
                                            const SurfaceField<scalar>& phi) {
    const PolyMesh& mesh = fv.mesh();
    const Time& time = fv.time();
    std::vector<scalar> corr(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    const std::string U_name = "ddtCorrDdt0(" + U.name() + ")", phi_name = "ddtCorrDdt0(" + phi.name() + ")";
    const auto ddt0 = cn.old_derivative(U_name, time, detail::flat_old_level(U, 1), detail::flat_old_level(U, 2));
    const auto phi0 = phi.old_time(1);
    const auto phi00 = phi.n_old_times() >= 2 ? phi.old_time(2) : phi0;
    const auto dphidt0 = cn.old_derivative(phi_name, time, phi0, phi00, OldOldLevel::made_on_first_use);
    const scalar r = cn.coefficient(U_name, time) / time.delta_t(), psi = cn.psi();
    const auto U0 = U.old_time(1);
    auto d0 = [&](std::size_t k) { return Vec3(ddt0[3 * k], ddt0[3 * k + 1], ddt0[3 * k + 2]); };
    const auto Sf = mesh.face_areas();
    auto coupled = [&](std::size_t f, scalar phi_corr, scalar one_level_corr) { corr[f] = ddt_coupling(phi0[f], one_level_corr) * phi_corr; };
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    const auto U0f = old_level_faces(fv, U, 1, U0, [&](std::size_t p) { return U.old_boundary(1, p); });
    std::vector<Vec3> ddt0_cells(U0.size());
    for (std::size_t k = 0; k < U0.size(); ++k) ddt0_cells[k] = d0(k);
    // Boundary values follow the cells in the kept derivative, patch by patch.
    std::vector<std::size_t> patch_offsets(U.n_patches());
    for (std::size_t p = 0, o = U0.size(); p < U.n_patches(); o += U.old_boundary(1, p).size(), ++p) patch_offsets[p] = o;
    std::vector<Vec3> ddt0_patch;
    const auto ddt0f = old_level_faces(fv, U, 1, ddt0_cells, [&](std::size_t p) {
        ddt0_patch.resize(U.old_boundary(1, p).size());
        for (std::size_t i = 0; i < ddt0_patch.size(); ++i) ddt0_patch[i] = d0(patch_offsets[p] + i);
        return std::span<const Vec3>(ddt0_patch);
    });
    for (std::size_t f = 0; f < n_int; ++f) {
        coupled(f, r * phi0[f] + psi * dphidt0[f] - dot(Sf[f], r * U0f[f] + psi * ddt0f[f]), phi0[f] - dot(Sf[f], U0f[f]));
    }
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch) || U.boundary(p).fixes_value()) continue;
        const auto Ub0 = U.old_boundary(1, p);
        for (std::size_t i = 0; i < Ub0.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            const Vec3 rhs_b = r * Ub0[i] + psi * d0(patch_offsets[p] + i);
            coupled(f, r * phi0[f] + psi * dphidt0[f] - dot(Sf[f], rhs_b), phi0[f] - dot(Sf[f], Ub0[i]));
        }
    }
    return corr;
}

}  // namespace

namespace {

/// ddtCorr of Euler and backward from the old fluxes phi0 (and phi00 for two levels), as the face
/// values at the current geometry; the coupling coefficient scales by |phi0 - phi_mesh| (the old
/// flux relative to the faces, `mesh_flux` empty on a static mesh).
std::vector<scalar> ddt_corr_from_old_fluxes(const FvContext& fv, const DdtScheme& scheme, const VolField<Vec3>& U, int n_old,
                                             std::span<const scalar> phi0, std::span<const scalar> phi00,
                                             std::span<const scalar> mesh_flux = {}) {
    const PolyMesh& mesh = fv.mesh();
    std::vector<scalar> corr(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    const auto c = scheme.coefficients(fv.time(), n_old);
    const bool two_levels = n_old >= 2 && c[2] != 0;
    const scalar rdt = 1.0 / fv.time().delta_t();
    const auto U0 = U.old_time(1);
    const auto U00 = two_levels ? U.old_time(2) : U0;
    if (!two_levels) phi00 = phi0;
    const auto Sf = mesh.face_areas();
    const auto U0f = old_level_faces(fv, U, 1, U0, [&](std::size_t p) { return U.old_boundary(1, p); });
    const auto U00f = two_levels ? old_level_faces(fv, U, 2, U00, [&](std::size_t p) { return U.old_boundary(2, p); }) : std::vector<Vec3>{};
    // phiCorr = c1 phi^n - c2 phi^{n-1} - S_f . (c1 U^n - c2 U^{n-1})_f, weighted by the coupling
    // beta = 1 - min(|phi^n - S_f . U^n_f| / (|phi^n| + small), 1) (the one-level difference for
    // every scheme, as OpenFOAM's backward scheme does too).
    auto coupled = [&](std::size_t f, scalar phi_corr, scalar one_level_corr) {
        corr[f] = ddt_coupling(mesh_flux.empty() ? phi0[f] : phi0[f] - mesh_flux[f], one_level_corr) * rdt * phi_corr;
    };
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) {
        const scalar one_level = phi0[f] - dot(Sf[f], U0f[f]);
        scalar phic = c[1] * one_level;
        if (two_levels) phic -= c[2] * (phi00[f] - dot(Sf[f], U00f[f]));
        coupled(f, phic, one_level);
    }
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch) || U.boundary(p).fixes_value()) continue;
        const auto Ub0 = U.old_boundary(1, p);
        const auto Ub00 = two_levels ? U.old_boundary(2, p) : Ub0;
        for (std::size_t i = 0; i < Ub0.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            const scalar one_level = phi0[f] - dot(Sf[f], Ub0[i]);
            scalar phic = c[1] * one_level;
            if (two_levels) phic -= c[2] * (phi00[f] - dot(Sf[f], Ub00[i]));
            coupled(f, phic, one_level);
        }
    }
    return corr;
}

}  // namespace

std::vector<scalar> ddt_corr(const FvContext& fv, const VolField<Vec3>& U, const SurfaceField<scalar>& phi, const std::string& key) {
    const DdtScheme& scheme = fv.ddt_scheme(key);
    if (scheme.is_steady() || U.n_old_times() < 1 || phi.n_old_times() < 1) return std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_faces()), 0.0);
    const int n_old = std::min(U.n_old_times(), phi.n_old_times());
    if (const auto* cn = dynamic_cast<const CrankNicolson*>(&scheme)) return ddt_corr_crank_nicolson(fv, *cn, U, phi);
    return ddt_corr_from_old_fluxes(fv, scheme, U, n_old, phi.old_time(1), n_old >= 2 ? phi.old_time(2) : phi.old_time(1));
}

std::vector<scalar> ddt_corr(const FvContext& fv, const VolField<Vec3>& U, const SurfaceField<Vec3>& Uf, const std::string& key) {
    const DdtScheme& scheme = fv.ddt_scheme(key);
    const PolyMesh& mesh = fv.mesh();
    if (scheme.is_steady() || U.n_old_times() < 1 || Uf.n_old_times() < 1) return std::vector<scalar>(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    if (dynamic_cast<const CrankNicolson*>(&scheme)) {
        fv.schemes().lookup(SchemeSection::ddt, key).fail("CrankNicolson on a moving mesh is not available", "Euler or backward");
    }
    const int n_old = std::min(U.n_old_times(), Uf.n_old_times());
    const auto Sf = mesh.face_areas();
    std::vector<std::vector<scalar>> old(static_cast<std::size_t>(n_old), std::vector<scalar>(Sf.size()));
    for (int l = 0; l < n_old; ++l) {
        const auto u = Uf.old_time(l + 1);
        for (std::size_t f = 0; f < Sf.size(); ++f) old[static_cast<std::size_t>(l)][f] = dot(Sf[f], u[f]);
    }
    return ddt_corr_from_old_fluxes(fv, scheme, U, n_old, old[0], old.back(), fv.mesh_flux());
}

template std::vector<scalar> interpolate<scalar>(const FvContext&, const VolField<scalar>&, const std::string&);
template std::vector<Vec3> interpolate<Vec3>(const FvContext&, const VolField<Vec3>&, const std::string&);
template std::vector<Vec3> grad<scalar>(const FvContext&, const VolField<scalar>&, const std::string&);
template std::vector<Tensor> grad<Vec3>(const FvContext&, const VolField<Vec3>&, const std::string&);
template std::vector<scalar> sn_grad<scalar>(const FvContext&, const VolField<scalar>&, const std::string&);
template std::vector<Vec3> sn_grad<Vec3>(const FvContext&, const VolField<Vec3>&, const std::string&);
template std::vector<scalar> sn_grad_correction<scalar>(const FvContext&, const VolField<scalar>&, const SnGradScheme&, std::span<const scalar>);
template std::vector<Vec3> sn_grad_correction<Vec3>(const FvContext&, const VolField<Vec3>&, const SnGradScheme&, std::span<const scalar>);

}  // namespace froude::fvc
