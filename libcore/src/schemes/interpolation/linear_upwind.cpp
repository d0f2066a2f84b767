// linearUpwind <grad scheme key>: upwind weights plus the explicit correction
//     phi_f - phi_U = (C_f - C_U) . (grad phi)_U,
// U the upwind cell, the gradient from the named gradSchemes entry (e.g. grad(U)). Second order.
// Across processor patches the upwind cell may be on the other side: its centre and gradient come
// from there.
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
        return upwind_weights(flux_, 0, static_cast<std::size_t>(vf.mesh().n_internal_faces()));
    }
    bool corrected() const override { return true; }
    std::vector<T> correction(const VolField<T>& vf) const override {
        const PolyMesh& mesh = fv_.mesh();
        const auto g = grad_.grad(vf);
        const bool coupled = vf.has_coupled_patches();
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        std::vector<T> corr(coupled ? static_cast<std::size_t>(mesh.n_faces()) : n_int);
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto C = mesh.cell_centres(), Cf = mesh.face_centres();
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto up = static_cast<std::size_t>(flux_[f] >= 0 ? own[f] : nei[f]);
            corr[f] = dot(Cf[f] - C[up], g[up]);
        }
        // Coupled faces: the upwind cell may be across, with its gradient from there.
        for (std::size_t p = 0; p < vf.n_patches(); ++p) {
            const CoupledBoundary<T>* cb = vf.boundary(p).coupled();
            if (!cb) continue;
            const auto gN = cb->across(std::span<const grad_t<T>>(g));
            const auto d = cb->deltas();
            const auto start = static_cast<std::size_t>(cb->patch().start);
            for (std::size_t i = 0; i < gN.size(); ++i) {
                const std::size_t f = start + i;
                const Vec3& CP = C[static_cast<std::size_t>(own[f])];
                corr[f] = flux_[f] >= 0 ? dot(Cf[f] - CP, g[static_cast<std::size_t>(own[f])]) : dot(Cf[f] - (CP + d[i]), gN[i]);
            }
        }
        return corr;
    }
    bool handles_coupled() const override { return true; }
    std::vector<scalar> coupled_weights(const VolField<T>&, const CoupledBoundary<T>& bc) const override {
        return upwind_weights(flux_, static_cast<std::size_t>(bc.patch().start), bc.size());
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
