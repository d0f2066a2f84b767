#pragma once
// generic: keeps a boundary condition Froude does not implement (type, entries and `value`) so that
// converters (fromFoam/toFoam) carry every OpenFOAM case through unchanged. Solvers never accept
// it: it has no coefficients.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class Generic : public BoundaryCondition<T> {
public:
    Generic(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T>, const BcContext&) override {}
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;

};

extern template class Generic<scalar>;
extern template class Generic<Vec3>;
extern template class Generic<SymmTensor>;
extern template class Generic<Tensor>;

}  // namespace froude
