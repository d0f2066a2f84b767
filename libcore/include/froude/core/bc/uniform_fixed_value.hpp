#pragma once
// uniformFixedValue: a fixed value the same on every face, a function of time (`uniformValue`, any
// Function1: constant, table, sine, ramps via scale).
#include <memory>

#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/field/function1.hpp"

namespace froude {

template <class T>
class UniformFixedValue : public FixedValue<T> {
public:
    UniformFixedValue(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;

private:
    std::unique_ptr<Function1<T>> value_;
};

extern template class UniformFixedValue<scalar>;
extern template class UniformFixedValue<Vec3>;
extern template class UniformFixedValue<SymmTensor>;
extern template class UniformFixedValue<Tensor>;

}  // namespace froude
