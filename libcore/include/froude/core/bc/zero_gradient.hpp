#pragma once
// zeroGradient: the face value equals the owner cell's value (zero normal gradient).
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class ZeroGradient : public BoundaryCondition<T> {
public:
    ZeroGradient(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;
    std::string write(int precision, bool binary) const override;

};

extern template class ZeroGradient<scalar>;
extern template class ZeroGradient<Vec3>;
extern template class ZeroGradient<SymmTensor>;
extern template class ZeroGradient<Tensor>;

}  // namespace froude
