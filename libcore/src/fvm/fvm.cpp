#include "froude/core/fvm/fvm.hpp"

#include <cmath>

#include "../bc/bc_common.hpp"
#include "../schemes/ddt/old_levels.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/schemes/scheme_stream.hpp"
#include "froude/core/schemes/sn_grad_scheme.hpp"

namespace froude::fvm {

template <class T>
FvMatrix<T> ddt(const FvContext& fv, VolField<T>& psi, const std::string& key) {
    return ddt(fv, psi, fv.ddt_scheme(key));
}

template <class T>
FvMatrix<T> ddt(const FvContext& fv, VolField<T>& psi, const DdtScheme& scheme) {
    FvMatrix<T> m(fv, psi);
    if (scheme.is_steady()) return m;
    const int n_old = psi.n_old_times();
    const scalar rdt = 1.0 / fv.time().delta_t();
    const auto V = fv.mesh().cell_volumes();
    if (const auto* cn = dynamic_cast<const CrankNicolson*>(&scheme)) {
        // r V psi = r V psi0 + psi_cn ddt0 V  (ddt0: the cells' part of the kept derivative)
        const std::string name = "ddt0(" + psi.name() + ")";
        const auto ddt0 = cn->old_derivative(name, fv.time(), detail::flat_old_level(psi, 1), detail::flat_old_level(psi, 2));
        const scalar r = cn->coefficient(name, fv.time()) * rdt;
        const auto psi0 = n_old >= 1 ? psi.old_time(1) : std::span<const T>(psi.cells());
        for (std::size_t i = 0; i < V.size(); ++i) {
            m.matrix().diag(static_cast<label>(i)) += r * V[i];
            T rhs = r * psi0[i];
            for (int k = 0; k < n_components_v<T>; ++k) component(rhs, k) += cn->psi() * ddt0[i * n_components_v<T> + static_cast<std::size_t>(k)];
            m.source()[i] += V[i] * rhs;
        }
        return m;
    }
    const auto c = scheme.coefficients(fv.time(), n_old);
    const auto psi0 = n_old >= 1 ? psi.old_time(1) : std::span<const T>(psi.cells());
    const bool has_00 = n_old >= 2 && c[2] != 0;
    const auto psi00 = has_00 ? psi.old_time(2) : psi0;
    for (std::size_t i = 0; i < V.size(); ++i) {
        m.matrix().diag(static_cast<label>(i)) += c[0] * rdt * V[i];
        T rhs = c[1] * psi0[i];
        if (has_00) rhs -= c[2] * psi00[i];
        m.source()[i] += rdt * V[i] * rhs;
    }
    return m;
}

template <class T>
FvMatrix<T> ddt(const FvContext& fv, const VolField<scalar>& rho, VolField<T>& psi, const std::string& key) {
    const DdtScheme& scheme = fv.ddt_scheme(key);
    FvMatrix<T> m(fv, psi);
    if (scheme.is_steady()) return m;
    if (dynamic_cast<const CrankNicolson*>(&scheme)) {
        fv.schemes().lookup(SchemeSection::ddt, key).fail("CrankNicolson is not available for a variable-density time derivative yet",
                                                          "Euler or backward");
    }
    const int n_old = std::min(psi.n_old_times(), rho.n_old_times());
    const auto c = scheme.coefficients(fv.time(), n_old);
    const scalar rdt = 1.0 / fv.time().delta_t();
    const auto V = fv.mesh().cell_volumes();
    const auto psi0 = n_old >= 1 ? psi.old_time(1) : std::span<const T>(psi.cells());
    const auto rho0 = n_old >= 1 ? rho.old_time(1) : rho.cells();
    const bool has_00 = n_old >= 2 && c[2] != 0;
    const auto psi00 = has_00 ? psi.old_time(2) : psi0;
    const auto rho00 = has_00 ? rho.old_time(2) : rho0;
    const auto r = rho.cells();
    for (std::size_t i = 0; i < V.size(); ++i) {
        m.matrix().diag(static_cast<label>(i)) += c[0] * rdt * r[i] * V[i];
        T rhs = (c[1] * rho0[i]) * psi0[i];
        if (has_00) rhs -= (c[2] * rho00[i]) * psi00[i];
        m.source()[i] += rdt * V[i] * rhs;
    }
    return m;
}

template <class T>
FvMatrix<T> div(const FvContext& fv, const SurfaceField<scalar>& phi, VolField<T>& psi, const std::string& key) {
    bool bounded = false;
    const auto scheme = fv.convection_scheme<T>(key, phi.faces(), &bounded);
    FvMatrix<T> m = div(fv, phi.faces(), psi, *scheme);
    if (bounded) m -= Sp(fv, fvc::div(fv, phi.faces()), psi);
    return m;
}

template <class T>
FvMatrix<T> div(const FvContext& fv, std::span<const scalar> flux, VolField<T>& psi, const InterpolationScheme<T>& scheme_ref) {
    const InterpolationScheme<T>* scheme = &scheme_ref;
    FvMatrix<T> m(fv, psi);
    const PolyMesh& mesh = fv.mesh();
    const auto& pat = *fv.pattern();
    auto a = m.matrix().values();
    const auto own = pat.face_owner(), nei = pat.face_neighbour(), up = pat.face_upper(), lo = pat.face_lower();
    const auto w = scheme->weights(psi);
    for (std::size_t f = 0; f < own.size(); ++f) {
        const scalar lower = -w[f] * flux[f];
        const scalar upper = lower + flux[f];
        a[static_cast<std::size_t>(up[f])] = upper;
        a[static_cast<std::size_t>(lo[f])] = lower;
        m.matrix().diag(own[f]) -= lower;
        m.matrix().diag(nei[f]) -= upper;
    }
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        if (const CoupledBoundary<T>* cb = psi.boundary(p).coupled()) {
            // As an internal face; the boundary coefficient multiplies the cell across.
            const auto wc = scheme->coupled_weights(psi, *cb);
            for (std::size_t i = 0; i < wc.size(); ++i) {
                const scalar phib = flux[static_cast<std::size_t>(patch.start) + i];
                m.internal_coeffs()[p][i] = detail::filled<T>(phib * wc[i]);
                m.boundary_coeffs()[p][i] = detail::filled<T>(-phib * (1 - wc[i]));
            }
            continue;
        }
        const auto vc = psi.boundary(p).value_coeffs();
        for (std::size_t i = 0; i < vc.internal.size(); ++i) {
            const scalar phib = flux[static_cast<std::size_t>(patch.start) + i];
            m.internal_coeffs()[p][i] = phib * vc.internal[i];
            m.boundary_coeffs()[p][i] = -phib * vc.boundary[i];
        }
    }
    if (scheme->corrected()) {
        const auto corr = scheme->correction(psi);
        for (std::size_t f = 0; f < own.size(); ++f) {
            const T c = flux[f] * corr[f];
            m.source()[static_cast<std::size_t>(own[f])] -= c;
            m.source()[static_cast<std::size_t>(nei[f])] += c;
        }
        // Coupled faces (corr then covers every face, zero on the others).
        const auto mesh_own = mesh.owner();
        for (std::size_t f = own.size(); f < corr.size(); ++f) m.source()[static_cast<std::size_t>(mesh_own[f])] -= flux[f] * corr[f];
    }
    return m;
}

template <class T>
FvMatrix<T> laplacian(const FvContext& fv, std::span<const scalar> gamma_faces, VolField<T>& psi, const std::string& key) {
    const Entry& e = fv.schemes().lookup(SchemeSection::laplacian, key);
    TokenCursor spec(e.tokens(), e);
    read_scheme_name(spec, {"Gauss"}, "laplacian scheme");
    make_interpolation<scalar>(fv, {}, spec);  // the diffusivity's interpolation (used by the callers)
    const SnGradScheme sn = SnGradScheme::read(spec);
    spec.expect_end();

    const PolyMesh& mesh = fv.mesh();
    FvMatrix<T> m(fv, psi);
    const auto& pat = *fv.pattern();
    auto a = m.matrix().values();
    const auto own = pat.face_owner(), nei = pat.face_neighbour(), up = pat.face_upper(), lo = pat.face_lower();
    const auto dc = sn.uses_non_orthogonal_deltas() ? fv.non_orth_delta_coeffs() : fv.delta_coeffs();
    const auto magSf = mesh.face_mag_areas();
    for (std::size_t f = 0; f < own.size(); ++f) {
        const scalar coeff = dc[f] * gamma_faces[f] * magSf[f];
        a[static_cast<std::size_t>(up[f])] = coeff;
        a[static_cast<std::size_t>(lo[f])] = coeff;
        m.matrix().diag(own[f]) -= coeff;
        m.matrix().diag(nei[f]) -= coeff;
    }
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        const CoupledBoundary<T>* cb = psi.boundary(p).coupled();
        // Coupled faces take the scheme's delta coefficients, as internal faces do.
        const auto gc = cb ? cb->gradient_coeffs(sn.uses_non_orthogonal_deltas()) : psi.boundary(p).gradient_coeffs();
        for (std::size_t i = 0; i < gc.internal.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            const scalar g = gamma_faces[f] * magSf[f];
            m.internal_coeffs()[p][i] = g * gc.internal[i];
            m.boundary_coeffs()[p][i] = -g * gc.boundary[i];
        }
    }
    if (sn.corrected()) {
        // Explicit non-orthogonal correction in the source, kept for flux().
        const auto corr = fvc::sn_grad_correction(fv, psi, sn, dc);
        std::vector<T> corr_flux(corr.size());
        for (std::size_t f = 0; f < own.size(); ++f) {
            corr_flux[f] = gamma_faces[f] * magSf[f] * corr[f];
            m.source()[static_cast<std::size_t>(own[f])] -= corr_flux[f];
            m.source()[static_cast<std::size_t>(nei[f])] += corr_flux[f];
        }
        // Coupled faces (if any: corr then covers every face, zero on the others).
        const auto mesh_own = mesh.owner();
        for (std::size_t f = own.size(); f < corr.size(); ++f) {
            corr_flux[f] = gamma_faces[f] * magSf[f] * corr[f];
            m.source()[static_cast<std::size_t>(mesh_own[f])] -= corr_flux[f];
        }
        m.set_face_flux_correction(std::move(corr_flux));
    }
    return m;
}

template <class T>
FvMatrix<T> laplacian(const FvContext& fv, scalar gamma, VolField<T>& psi, const std::string& key) {
    const std::vector<scalar> g(static_cast<std::size_t>(fv.mesh().n_faces()), gamma);
    return laplacian(fv, std::span<const scalar>(g), psi, key);
}

template <class T>
FvMatrix<T> laplacian(const FvContext& fv, const VolField<scalar>& gamma, VolField<T>& psi, const std::string& key) {
    const Entry& e = fv.schemes().lookup(SchemeSection::laplacian, key);
    TokenCursor spec(e.tokens(), e);
    read_scheme_name(spec, {"Gauss"}, "laplacian scheme");
    const auto interp = make_interpolation<scalar>(fv, {}, spec);
    const auto g = interpolate(gamma, *interp);
    return laplacian(fv, std::span<const scalar>(g), psi, key);
}

template <class T>
FvMatrix<T> Sp(const FvContext& fv, std::span<const scalar> rho, VolField<T>& psi) {
    FvMatrix<T> m(fv, psi);
    const auto V = fv.mesh().cell_volumes();
    for (std::size_t i = 0; i < V.size(); ++i) m.matrix().diag(static_cast<label>(i)) += V[i] * rho[i];
    return m;
}

template <class T>
FvMatrix<T> Su(const FvContext& fv, std::span<const T> s, VolField<T>& psi) {
    FvMatrix<T> m(fv, psi);
    m.add_source(s);
    return m;
}

template <class T>
FvMatrix<T> SuSp(const FvContext& fv, std::span<const scalar> rho, VolField<T>& psi) {
    FvMatrix<T> m(fv, psi);
    const auto V = fv.mesh().cell_volumes();
    const auto cells = psi.cells();
    for (std::size_t i = 0; i < V.size(); ++i) {
        m.matrix().diag(static_cast<label>(i)) += V[i] * std::max(rho[i], 0.0);
        m.source()[i] -= V[i] * std::min(rho[i], 0.0) * cells[i];
    }
    return m;
}

#define FROUDE_INSTANTIATE(T)                                                                                        \
    template FvMatrix<T> ddt<T>(const FvContext&, VolField<T>&, const std::string&);                                 \
    template FvMatrix<T> ddt<T>(const FvContext&, VolField<T>&, const DdtScheme&);                                    \
    template FvMatrix<T> ddt<T>(const FvContext&, const VolField<scalar>&, VolField<T>&, const std::string&);        \
    template FvMatrix<T> div<T>(const FvContext&, const SurfaceField<scalar>&, VolField<T>&, const std::string&);    \
    template FvMatrix<T> div<T>(const FvContext&, std::span<const scalar>, VolField<T>&, const InterpolationScheme<T>&); \
    template FvMatrix<T> laplacian<T>(const FvContext&, scalar, VolField<T>&, const std::string&);                   \
    template FvMatrix<T> laplacian<T>(const FvContext&, const VolField<scalar>&, VolField<T>&, const std::string&);  \
    template FvMatrix<T> laplacian<T>(const FvContext&, std::span<const scalar>, VolField<T>&, const std::string&);  \
    template FvMatrix<T> Sp<T>(const FvContext&, std::span<const scalar>, VolField<T>&);                             \
    template FvMatrix<T> Su<T>(const FvContext&, std::span<const T>, VolField<T>&);                                  \
    template FvMatrix<T> SuSp<T>(const FvContext&, std::span<const scalar>, VolField<T>&);
FROUDE_INSTANTIATE(scalar)
FROUDE_INSTANTIATE(Vec3)
#undef FROUDE_INSTANTIATE

}  // namespace froude::fvm
