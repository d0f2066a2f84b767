#pragma once
// mixed: a blend of a fixed value and a fixed gradient per face (OpenFOAM's mixed),
//     face value = f refValue + (1 - f) (cell + refGradient / deltaCoeffs),  f = valueFraction in [0, 1].
// Also the base of the conditions that switch between the two by themselves (inletOutlet; in
// libvof variableHeightFlowRate, outletPhaseMeanVelocity): they set ref_value_, ref_gradient_ and
// fraction_ and then call Mixed::evaluate.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class Mixed : public BoundaryCondition<T> {
public:
    /// The `mixed` condition: refValue, refGradient and valueFraction from the dictionary.
    Mixed(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;
    /// As OpenFOAM's mixed: the value is (partly) fixed, so the level is set and the ddt flux
    /// correction vanishes; not overwritten by a derived field.
    bool fixes_value() const override { return true; }
    bool assignable() const override { return false; }

protected:
    /// For derived conditions: reference values, gradients and fractions start at zero (zero
    /// gradient) and are theirs to set.
    Mixed(const PolyMesh& mesh, label patch, const Dict& params);

    std::vector<T> ref_value_;
    std::vector<T> ref_gradient_;
    std::vector<scalar> fraction_;  ///< 1 where the value is fixed, 0 where the gradient is
};

extern template class Mixed<scalar>;
extern template class Mixed<Vec3>;
extern template class Mixed<SymmTensor>;
extern template class Mixed<Tensor>;

}  // namespace froude
