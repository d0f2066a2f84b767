#pragma once
// symmetry, symmetryPlane and slip: the face value is the owner value with its normal component removed,
// v_f = v - n (n . v) for vectors (the mean of the value and its mirror image for tensors; zero
// gradient for scalars). Coefficients are OpenFOAM's transform-BC diagonal: 1 - |n_i| per component.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class Symmetry : public BoundaryCondition<T> {
public:
    Symmetry(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;

protected:
    std::vector<T> internal_;  ///< owner values at the last evaluate
};

extern template class Symmetry<scalar>;
extern template class Symmetry<Vec3>;
extern template class Symmetry<SymmTensor>;
extern template class Symmetry<Tensor>;

}  // namespace froude
