// linear: distance weights w = |C_N - f| / (|f - C_P| + |C_N - f|) along the face normal
// (the mesh's weights, as OpenFOAM computes them). Second order on smooth meshes.
#include "froude/core/schemes/fv_context.hpp"
#include "schemes.hpp"

namespace froude::detail {

namespace {
template <class T>
class Linear final : public InterpolationScheme<T> {
public:
    explicit Linear(const FvContext& fv) : fv_(fv) {}
    std::vector<scalar> weights(const VolField<T>&) const override {
        const auto w = fv_.mesh().weights();
        return {w.begin(), w.end()};
    }
    bool handles_coupled() const override { return true; }
    std::vector<scalar> coupled_weights(const VolField<T>&, const CoupledBoundary<T>& bc) const override {
        return {bc.weights().begin(), bc.weights().end()};
    }

private:
    const FvContext& fv_;
};
}  // namespace

template <class T>
void register_linear(InterpolationRegistry<T>& r) {
    r.add("linear", [](const FvContext& fv, std::span<const scalar>, TokenCursor&) -> std::unique_ptr<InterpolationScheme<T>> {
        return std::make_unique<Linear<T>>(fv);
    }, ParamSchema("linear", "central differencing (second order)"));
}

template void register_linear<scalar>(InterpolationRegistry<scalar>&);
template void register_linear<Vec3>(InterpolationRegistry<Vec3>&);

}  // namespace froude::detail
