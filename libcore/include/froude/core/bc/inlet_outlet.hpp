#pragma once
// inletOutlet: fixed value `inletValue` where the flux enters (phi < 0), zero gradient where it leaves;
// OpenFOAM's mixed condition with valueFraction = 1 - pos0(phi).
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class InletOutlet : public BoundaryCondition<T> {
public:
    InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;
    bool assignable() const override { return false; }

protected:
    std::vector<T> inlet_value_;
    std::vector<scalar> fraction_;  ///< 1 where inflow, 0 where outflow
};

extern template class InletOutlet<scalar>;
extern template class InletOutlet<Vec3>;
extern template class InletOutlet<SymmTensor>;
extern template class InletOutlet<Tensor>;

}  // namespace froude
