#include "froude/core/schemes/interpolation/interpolation_scheme.hpp"

#include "froude/core/schemes/fv_context.hpp"
#include "froude/core/schemes/scheme_stream.hpp"
#include "schemes.hpp"

namespace froude {

namespace detail {
std::span<const scalar> require_flux(std::span<const scalar> flux, const TokenCursor& spec, const std::string& scheme) {
    if (flux.empty()) {
        spec.entry().fail("interpolation scheme '" + scheme + "' needs a face flux, and this term has none",
                          "a scheme without upwinding (linear)");
    }
    return flux;
}
}  // namespace detail

template <class T>
std::vector<scalar> InterpolationScheme<T>::coupled_weights(const VolField<T>& vf, const CoupledBoundary<T>& bc) const {
    throw ContractError("interpolating " + vf.name() + " across coupled patch " + bc.patch().name + " with a scheme that does not handle it");
}

template <class T>
std::unique_ptr<InterpolationScheme<T>> make_interpolation(const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) {
    const auto& r = fv.interpolation_registry<T>();
    const std::string name = read_scheme_name(spec, r.names(), r.what());
    auto scheme = r.create(name, spec.entry(), fv, flux, spec);
    if (!scheme->handles_coupled()) {
        for (const Patch& p : fv.mesh().patches()) {
            if (p.type != "processor" && p.type != "cyclic") continue;
            spec.entry().fail("interpolation scheme '" + name + "' is not available across " + p.type + " patches yet (" + p.name + ")",
                              "linear, upwind, linearUpwind or limitedLinear on a mesh with coupled patches");
        }
    }
    return scheme;
}

template <class T>
std::vector<T> interpolate(const VolField<T>& vf, const InterpolationScheme<T>& scheme) {
    const PolyMesh& mesh = vf.mesh();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    std::vector<T> f(static_cast<std::size_t>(mesh.n_faces()));
    const auto w = scheme.weights(vf);
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto c = vf.cells();
    for (std::size_t i = 0; i < n_int; ++i) {
        f[i] = w[i] * c[static_cast<std::size_t>(own[i])] + (1 - w[i]) * c[static_cast<std::size_t>(nei[i])];
    }
    std::vector<T> corr;
    if (scheme.corrected()) {
        corr = scheme.correction(vf);
        for (std::size_t i = 0; i < n_int; ++i) f[i] += corr[i];
    }
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        if (const CoupledBoundary<T>* cb = vf.boundary(p).coupled()) {
            const auto wc = scheme.coupled_weights(vf, *cb);
            const auto N = cb->neighbour_values();
            for (std::size_t i = 0; i < wc.size(); ++i) {
                const std::size_t fi = static_cast<std::size_t>(patch.start) + i;
                f[fi] = wc[i] * c[static_cast<std::size_t>(own[fi])] + (1 - wc[i]) * N[i];
                if (fi < corr.size()) f[fi] += corr[fi];
            }
            continue;
        }
        const auto v = vf.boundary(p).values();
        std::copy(v.begin(), v.end(), f.begin() + patch.start);
    }
    return f;
}

template <class T>
void register_interpolation_schemes(InterpolationRegistry<T>& r) {
    detail::register_linear(r);
    detail::register_upwind(r);
    detail::register_linear_upwind(r);
    detail::register_limited(r);
    detail::register_skew_corrected(r);
}

template <class T>
std::unique_ptr<InterpolationScheme<T>> make_upwind(std::span<const scalar> flux) {
    return detail::make_upwind_scheme<T>(flux);
}

template class InterpolationScheme<scalar>;
template class InterpolationScheme<Vec3>;

#define FROUDE_INSTANTIATE(T)                                                                                          \
    template std::unique_ptr<InterpolationScheme<T>> make_interpolation<T>(const FvContext&, std::span<const scalar>, TokenCursor&); \
    template std::vector<T> interpolate<T>(const VolField<T>&, const InterpolationScheme<T>&);                        \
    template void register_interpolation_schemes<T>(InterpolationRegistry<T>&);                                   \
    template std::unique_ptr<InterpolationScheme<T>> make_upwind<T>(std::span<const scalar>);
FROUDE_INSTANTIATE(scalar)
FROUDE_INSTANTIATE(Vec3)
#undef FROUDE_INSTANTIATE

}  // namespace froude
