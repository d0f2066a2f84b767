// linearUpwind <grad scheme key>: upwind weights plus the explicit correction
//     phi_f - phi_U = (C_f - C_U) . (grad phi)_U,
// U the upwind cell, the gradient from the named gradSchemes entry (e.g. grad(U)). Second order.
#include "froude/core/schemes/fv_context.hpp"
#include "schemes.hpp"

namespace froude::detail {

namespace {
template <class T>
class LinearUpwind final : public InterpolationScheme<T> {
public:
    LinearUpwind(const FvContext& fv, std::span<const scalar> flux, const GradScheme<T>& grad)
        : fv_(fv), flux_(flux), grad_(grad) {}
    std::vector<scalar> weights(const VolField<T>& vf) const override {
        std::vector<scalar> w(static_cast<std::size_t>(vf.mesh().n_internal_faces()));
        for (std::size_t f = 0; f < w.size(); ++f) w[f] = flux_[f] >= 0 ? 1.0 : 0.0;
        return w;
    }
    bool corrected() const override { return true; }
    std::vector<T> correction(const VolField<T>& vf) const override {
        const PolyMesh& mesh = fv_.mesh();
        const auto g = grad_.grad(vf);
        std::vector<T> corr(static_cast<std::size_t>(mesh.n_internal_faces()));
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto C = mesh.cell_centres(), Cf = mesh.face_centres();
        for (std::size_t f = 0; f < corr.size(); ++f) {
            const auto up = static_cast<std::size_t>(flux_[f] >= 0 ? own[f] : nei[f]);
            corr[f] = dot(Cf[f] - C[up], g[up]);
        }
        return corr;
    }

private:
    const FvContext& fv_;
    std::span<const scalar> flux_;
    const GradScheme<T>& grad_;
};
}  // namespace

template <class T>
void register_linear_upwind(InterpolationRegistry<T>& r) {
    r.add("linearUpwind", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> std::unique_ptr<InterpolationScheme<T>> {
        require_flux(flux, spec, "linearUpwind");
        if (spec.at_end() || !spec.peek().is_word()) spec.fail("the gradient scheme's key after linearUpwind, e.g. grad(U)");
        const std::string grad_key = spec.next().text;
        return std::make_unique<LinearUpwind<T>>(fv, flux, fv.grad_scheme<T>(grad_key));
    }, ParamSchema("linearUpwind", "second-order upwind: upwind value extrapolated with the cell gradient"));
}

template void register_linear_upwind<scalar>(InterpolationRegistry<scalar>&);
template void register_linear_upwind<Vec3>(InterpolationRegistry<Vec3>&);

}  // namespace froude::detail
