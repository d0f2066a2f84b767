#include "froude/core/bc/uniform_fixed_value.hpp"

namespace froude {

template <class T>
UniformFixedValue<T>::UniformFixedValue(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : FixedValue<T>(mesh, patch, params, cells), value_(read_function1<T>(params, "uniformValue")) {
    evaluate(cells, {});
}

template <class T>
void UniformFixedValue<T>::evaluate(std::span<const T>, const BcContext& ctx) {
    std::fill(this->values_.begin(), this->values_.end(), value_->value(ctx.time));
}

template class UniformFixedValue<scalar>;
template class UniformFixedValue<Vec3>;
template class UniformFixedValue<SymmTensor>;
template class UniformFixedValue<Tensor>;

}  // namespace froude
