#pragma once
// fixedValue: the face value is prescribed (`value`). Also the base of noSlip and uniformFixedValue.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class FixedValue : public BoundaryCondition<T> {
public:
    FixedValue(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;
    bool fixes_value() const override { return true; }

};

extern template class FixedValue<scalar>;
extern template class FixedValue<Vec3>;
extern template class FixedValue<SymmTensor>;
extern template class FixedValue<Tensor>;

}  // namespace froude
