// skewCorrected <scheme>: the wrapped scheme's weights and correction plus the skew correction
//     (C_f - C_i) . (w grad_P + (1 - w) grad_N),
// C_i where the line between the cell centres crosses the face, w the linear weight. On a skewed
// mesh linear interpolation is second order at C_i, not at the face centre; the correction moves
// the value to C_f. The gradient is the least-squares one (exact for linear fields on any mesh;
// OpenFOAM takes Gauss linear, whose own error on a skewed mesh is of order one).
#include "froude/core/schemes/fv_context.hpp"
#include "schemes.hpp"

namespace froude::detail {

namespace {
template <class T>
class SkewCorrected final : public InterpolationScheme<T> {
public:
    SkewCorrected(const FvContext& fv, std::unique_ptr<InterpolationScheme<T>> base) : fv_(fv), base_(std::move(base)) {}
    std::vector<scalar> weights(const VolField<T>& vf) const override { return base_->weights(vf); }
    bool corrected() const override { return true; }
    std::vector<T> correction(const VolField<T>& vf) const override {
        const PolyMesh& mesh = fv_.mesh();
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        std::vector<T> corr = base_->corrected() ? base_->correction(vf) : std::vector<T>(n_int);
        const auto g = fv_.least_squares_grad<T>().grad(vf);
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto w = mesh.weights();
        const auto k = fv_.skew_correction_vectors();
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
            corr[f] += dot(k[f], w[f] * g[P] + (1 - w[f]) * g[N]);
        }
        return corr;
    }

private:
    const FvContext& fv_;
    std::unique_ptr<InterpolationScheme<T>> base_;
};
}  // namespace

template <class T>
void register_skew_corrected(InterpolationRegistry<T>& r) {
    r.add("skewCorrected", [](const FvContext& fv, std::span<const scalar> flux, TokenCursor& spec) -> std::unique_ptr<InterpolationScheme<T>> {
        return std::make_unique<SkewCorrected<T>>(fv, make_interpolation<T>(fv, flux, spec));
    }, ParamSchema("skewCorrected", "a scheme plus the correction from where the cell-centre line crosses the face to its centre; then the scheme"));
}

template void register_skew_corrected<scalar>(InterpolationRegistry<scalar>&);
template void register_skew_corrected<Vec3>(InterpolationRegistry<Vec3>&);

}  // namespace froude::detail
