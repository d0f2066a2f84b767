// upwind: the face takes the upwind cell's value, w = 1 where the flux leaves the owner
// (phi >= 0), else 0. First order, bounded.
#include "froude/core/schemes/fv_context.hpp"
#include "schemes.hpp"

namespace froude::detail {

namespace {
template <class T>
class Upwind final : public InterpolationScheme<T> {
public:
    explicit Upwind(std::span<const scalar> flux) : flux_(flux) {}
    std::vector<scalar> weights(const VolField<T>& vf) const override {
        return upwind_weights(flux_, 0, static_cast<std::size_t>(vf.mesh().n_internal_faces()));
    }
    bool handles_coupled() const override { return true; }
    std::vector<scalar> coupled_weights(const VolField<T>&, const CoupledBoundary<T>& bc) const override {
        return upwind_weights(flux_, static_cast<std::size_t>(bc.patch().start), bc.size());
    }

private:
    std::span<const scalar> flux_;
};
}  // namespace

std::vector<scalar> upwind_weights(std::span<const scalar> flux, std::size_t start, std::size_t n) {
    std::vector<scalar> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = flux[start + i] >= 0 ? 1.0 : 0.0;
    return w;
}

template <class T>
std::unique_ptr<InterpolationScheme<T>> make_upwind_scheme(std::span<const scalar> flux) {
    return std::make_unique<Upwind<T>>(flux);
}

template <class T>
void register_upwind(InterpolationRegistry<T>& r) {
    r.add("upwind", [](const FvContext&, std::span<const scalar> flux, TokenCursor& spec) -> std::unique_ptr<InterpolationScheme<T>> {
        return std::make_unique<Upwind<T>>(require_flux(flux, spec, "upwind"));
    }, ParamSchema("upwind", "first-order upwind (bounded)"));
}

template void register_upwind<scalar>(InterpolationRegistry<scalar>&);
template std::unique_ptr<InterpolationScheme<scalar>> make_upwind_scheme<scalar>(std::span<const scalar>);
template std::unique_ptr<InterpolationScheme<Vec3>> make_upwind_scheme<Vec3>(std::span<const scalar>);
template void register_upwind<Vec3>(InterpolationRegistry<Vec3>&);

}  // namespace froude::detail
