#pragma once
// calculated: face values set by the code that owns the field (derived fields); it has no implicit coefficients.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class Calculated : public BoundaryCondition<T> {
public:
    Calculated(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;
    std::vector<T> sn_grad(std::span<const T> cells) const override;
};

extern template class Calculated<scalar>;
extern template class Calculated<Vec3>;
extern template class Calculated<SymmTensor>;
extern template class Calculated<Tensor>;

}  // namespace froude
