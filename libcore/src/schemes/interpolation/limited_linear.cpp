// TVD-limited schemes: w = L w_linear + (1 - L) w_upwind per face, the limiter L(r) of the
// gradient ratio (OpenFOAM's NVD/TVD form, d = C_N - C_P):
//     r = 2 (d . grad phi_U) / (phi_N - phi_P) - 1        (U the upwind cell)
//     limitedLinear k:    L = max(min(2 r / k, 1), 0)      (k in [0,1]; 1 = most limited)
//     vanLeer:            L = (r + |r|) / (1 + |r|)
//     limitedLinear01 k:  limitedLinear k, and upwind where a value leaves [0, 1]
// For vectors the limiter is computed from |phi|^2 (OpenFOAM's magSqr limit function), or, in the
// V variants (limitedLinearV, vanLeerV), along the direction of the face difference
// dphi = phi_N - phi_P (OpenFOAM's NVDVTVDV):
//     r = 2 (dphi . (d . grad phi_U)) / (dphi . dphi) - 1.
// The limiter's gradient is Gauss linear. Across processor patches the faces are limited as
// internal ones, with the cell values and gradients from the other side: weights() computes every
// face's limiter (its exchanges are the same on every process) and keeps the coupled faces'
// weights for the coupled_weights() calls that follow it for the same field values (a call not
// preceded so is a contract error: its exchanges would not match the other processes').
#include <algorithm>
#include <cmath>

#include "../grad/gauss_grad.hpp"
#include "froude/core/schemes/fv_context.hpp"
#include "froude/core/schemes/scheme_stream.hpp"
#include "froude/core/util/error.hpp"
#include "schemes.hpp"

namespace froude::detail {

namespace {

enum class Limiter { limited_linear, van_leer };

inline scalar lim_value(scalar v) { return v; }
inline scalar lim_value(const Vec3& v) { return mag_sqr(v); }

/// The limiter's Gauss linear gradient of q(vf): q of the cell values interpolated linearly to
/// internal and coupled faces (`q_across[p]`: q of the cells across coupled patch p), q of the
/// boundary values on other patches (`q_cells` holds q of the cells).
template <class T, class Q, class F>
std::vector<grad_t<Q>> limiter_gradient(const PolyMesh& mesh, const VolField<T>& vf, std::span<const Q> q_cells,
                                        const std::vector<std::vector<Q>>& q_across, F q) {
    std::vector<Q> qf(static_cast<std::size_t>(mesh.n_faces()));
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto w = mesh.weights();
    for (std::size_t f = 0; f < static_cast<std::size_t>(mesh.n_internal_faces()); ++f) {
        qf[f] = w[f] * q_cells[static_cast<std::size_t>(own[f])] + (1 - w[f]) * q_cells[static_cast<std::size_t>(nei[f])];
    }
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        if (const CoupledBoundary<T>* cb = vf.boundary(p).coupled()) {
            const auto wc = cb->weights();
            for (std::size_t i = 0; i < wc.size(); ++i) {
                const std::size_t f = static_cast<std::size_t>(patch.start) + i;
                qf[f] = wc[i] * q_cells[static_cast<std::size_t>(own[f])] + (1 - wc[i]) * q_across[p][i];
            }
            continue;
        }
        const auto v = vf.boundary(p).values();
        for (std::size_t i = 0; i < v.size(); ++i) qf[static_cast<std::size_t>(patch.start) + i] = q(v[i]);
    }
    return gauss_grad<Q>(mesh, qf);
}

/// Per coupled patch of vf, f(bc, p, i, face, owner cell) for each of its faces i; empty for the others.
template <class T, class F>
std::vector<std::vector<scalar>> per_coupled_face(const VolField<T>& vf, F&& f) {
    std::vector<std::vector<scalar>> out(vf.n_patches());
    const auto own = vf.mesh().owner();
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        const CoupledBoundary<T>* cb = vf.boundary(p).coupled();
        if (!cb) continue;
        const auto start = static_cast<std::size_t>(cb->patch().start);
        out[p].resize(cb->size());
        for (std::size_t i = 0; i < cb->size(); ++i) out[p][i] = f(*cb, p, i, start + i, static_cast<std::size_t>(own[start + i]));
    }
    return out;
}

/// Values of `cells` across every coupled patch of vf (empty for the others).
template <class T, class V>
std::vector<std::vector<V>> across_all(const VolField<T>& vf, std::span<const V> cells) {
    std::vector<std::vector<V>> out(vf.n_patches());
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        if (const CoupledBoundary<T>* cb = vf.boundary(p).coupled()) out[p] = cb->across(cells);
    }
    return out;
}

template <class T>
class Limited final : public InterpolationScheme<T> {
public:
    Limited(const FvContext& fv, std::span<const scalar> flux, Limiter kind, scalar k, bool bounded01, bool directional = false)
        : fv_(fv), flux_(flux), kind_(kind), two_by_k_(2.0 / std::max(k, 1e-15)), bounded01_(bounded01), directional_(directional) {}

    std::vector<scalar> weights(const VolField<T>& vf) const override {
        Weights w = compute(vf);
        cache_field_ = &vf;
        cache_key_ = key(vf);
        cache_coupled_ = std::move(w.coupled);
        return std::move(w.internal);
    }
    bool handles_coupled() const override { return true; }
    std::vector<scalar> coupled_weights(const VolField<T>& vf, const CoupledBoundary<T>& bc) const override {
        FROUDE_REQUIRE(cache_field_ == &vf && cache_key_ == key(vf),
                       "limited scheme: coupled_weights() for " + vf.name() + " without weights() for the same values first");
        return cache_coupled_[static_cast<std::size_t>(bc.patch_index())];
    }

private:
    /// A fingerprint of the field's cell values (the coupled weights kept belong to them).
    static scalar key(const VolField<T>& vf) {
        scalar k = 0;
        for (std::size_t i = 0; i < vf.cells().size(); ++i) k += (1.0 + 1e-3 * static_cast<scalar>(i % 97)) * lim_value(vf.cells()[i]);
        return k;
    }
    struct Weights {
        std::vector<scalar> internal;               ///< internal faces
        std::vector<std::vector<scalar>> coupled;   ///< per patch: its faces if coupled, else empty
    };

    Weights compute(const VolField<T>& vf) const {
        if constexpr (std::is_same_v<T, Vec3>) {
            if (directional_) return directional_weights(vf);
        }
        const PolyMesh& mesh = fv_.mesh();
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        // The limited quantity in the cells (its face values and gradient: limiter_gradient).
        std::vector<scalar> lc(vf.cells().size());
        for (std::size_t c = 0; c < lc.size(); ++c) lc[c] = lim_value(vf.cells()[c]);
        const auto lc_across = across_all(vf, std::span<const scalar>(lc));
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto w_lin = mesh.weights();
        const auto grad = limiter_gradient<T, scalar>(mesh, vf, std::span<const scalar>(lc), lc_across, [](const T& v) { return lim_value(v); });
        const auto C = mesh.cell_centres();
        auto weight = [&](scalar flux, scalar lP, scalar lN, const Vec3& gP, const Vec3& gN, const Vec3& d, scalar wl) {
            scalar L = limiter(lP, lN, flux >= 0 ? gP : gN, d);
            if (bounded01_) {
                const scalar up = flux >= 0 ? lP : lN, down = flux >= 0 ? lN : lP;
                if (up < 0 || up > 1 || down < 0 || down > 1) L = 0;
            }
            return L * wl + (1 - L) * (flux >= 0 ? 1.0 : 0.0);
        };
        Weights out{std::vector<scalar>(n_int), std::vector<std::vector<scalar>>(vf.n_patches())};
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
            out.internal[f] = weight(flux_[f], lc[P], lc[N], grad[P], grad[N], C[N] - C[P], w_lin[f]);
        }
        const auto grad_across = across_all(vf, std::span<const Vec3>(grad));
        out.coupled = per_coupled_face(vf, [&](const CoupledBoundary<T>& cb, std::size_t p, std::size_t i, std::size_t f, std::size_t P) {
            return weight(flux_[f], lc[P], lc_across[p][i], grad[P], grad_across[p][i], cb.deltas()[i], cb.weights()[i]);
        });
        return out;
    }

    /// The V variants: one limiter per face from the vector difference's direction.
    Weights directional_weights(const VolField<Vec3>& vf) const {
        const PolyMesh& mesh = fv_.mesh();
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto w_lin = mesh.weights();
        const auto U = vf.cells();
        const auto U_across = across_all(vf, U);
        const auto grad = limiter_gradient<Vec3, Vec3>(mesh, vf, U, U_across, [](const Vec3& v) { return v; });
        const auto C = mesh.cell_centres();
        auto weight = [&](scalar flux, const Vec3& UP, const Vec3& UN, const Tensor& gP, const Tensor& gN, const Vec3& d, scalar wl) {
            const Vec3 dU = UN - UP;
            const scalar L = limiter_of(dot(dU, dU), dot(dU, dot(d, flux >= 0 ? gP : gN)));
            return L * wl + (1 - L) * (flux >= 0 ? 1.0 : 0.0);
        };
        Weights out{std::vector<scalar>(n_int), std::vector<std::vector<scalar>>(vf.n_patches())};
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
            out.internal[f] = weight(flux_[f], U[P], U[N], grad[P], grad[N], C[N] - C[P], w_lin[f]);
        }
        const auto grad_across = across_all(vf, std::span<const Tensor>(grad));
        out.coupled = per_coupled_face(vf, [&](const CoupledBoundary<Vec3>& cb, std::size_t p, std::size_t i, std::size_t f, std::size_t P) {
            return weight(flux_[f], U[P], U_across[p][i], grad[P], grad_across[p][i], cb.deltas()[i], cb.weights()[i]);
        });
        return out;
    }

    scalar limiter(scalar phiP, scalar phiN, const Vec3& grad_up, const Vec3& d) const { return limiter_of(phiN - phiP, dot(d, grad_up)); }

    /// L(r) with r = 2 upwind_diff / face_diff - 1: face_diff the difference across the face,
    /// upwind_diff the upwind cell's gradient along d (OpenFOAM's gradf and gradcf), r capped
    /// where the face difference vanishes.
    scalar limiter_of(scalar face_diff, scalar upwind_diff) const {
        scalar r;
        if (std::abs(upwind_diff) >= 1000 * std::abs(face_diff)) {
            r = 2 * 1000 * std::copysign(1.0, upwind_diff) * std::copysign(1.0, face_diff) - 1;
        } else {
            r = 2 * (upwind_diff / face_diff) - 1;
        }
        if (kind_ == Limiter::van_leer) return (r + std::abs(r)) / (1 + std::abs(r));
        return std::max(std::min(two_by_k_ * r, 1.0), 0.0);
    }

    const FvContext& fv_;
    std::span<const scalar> flux_;
    mutable const VolField<T>* cache_field_ = nullptr;
    mutable scalar cache_key_ = 0;
    mutable std::vector<std::vector<scalar>> cache_coupled_;
    Limiter kind_;
    scalar two_by_k_;
    bool bounded01_;
    bool directional_;
};

scalar read_k(TokenCursor& spec) {
    const scalar k = spec.read_scalar();
    if (k < 0 || k > 1) spec.fail("a limiter coefficient k between 0 and 1");
    return k;
}

}  // namespace

template <class T>
void register_limited(InterpolationRegistry<T>& r) {
    using Ptr = std::unique_ptr<InterpolationScheme<T>>;
    r.add("limitedLinear", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> Ptr {
        require_flux(flux, spec, "limitedLinear");
        return std::make_unique<Limited<T>>(fv, flux, Limiter::limited_linear, read_k(spec), false);
    }, ParamSchema("limitedLinear", "TVD linear/upwind blend; coefficient k in [0,1] (1: most limited)"));
    r.add("vanLeer", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> Ptr {
        require_flux(flux, spec, "vanLeer");
        return std::make_unique<Limited<T>>(fv, flux, Limiter::van_leer, 1, false);
    }, ParamSchema("vanLeer", "TVD scheme with van Leer's limiter"));
    if constexpr (std::is_same_v<T, Vec3>) {
        r.add("limitedLinearV", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> Ptr {
            require_flux(flux, spec, "limitedLinearV");
            return std::make_unique<Limited<T>>(fv, flux, Limiter::limited_linear, read_k(spec), false, true);
        }, ParamSchema("limitedLinearV", "limitedLinear with the limiter along the direction of the vector's change"));
        r.add("vanLeerV", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> Ptr {
            require_flux(flux, spec, "vanLeerV");
            return std::make_unique<Limited<T>>(fv, flux, Limiter::van_leer, 1, false, true);
        }, ParamSchema("vanLeerV", "vanLeer with the limiter along the direction of the vector's change"));
    }
    if constexpr (std::is_same_v<T, scalar>) {
        r.add("limitedLinear01", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> Ptr {
            require_flux(flux, spec, "limitedLinear01");
            return std::make_unique<Limited<T>>(fv, flux, Limiter::limited_linear, read_k(spec), true);
        }, ParamSchema("limitedLinear01", "limitedLinear for a quantity bounded by 0 and 1"));
    }
}

template void register_limited<scalar>(InterpolationRegistry<scalar>&);
template void register_limited<Vec3>(InterpolationRegistry<Vec3>&);

}  // namespace froude::detail
