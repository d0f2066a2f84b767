#pragma once
// Derived fields (1/A, HbyA, ...): boundary conditions of type `calculated` (`processor` on processor
// patches, exchanged on construction) whose values the code
// sets, initially the owner cells' values (OpenFOAM's extrapolatedCalculated); empty patches stay
// empty.
#include "froude/core/field/vol_field.hpp"

namespace froude {

template <class T>
VolField<T> calculated_field(std::string name, const PolyMesh& mesh, std::vector<T> cells, DimensionSet dims = {});

/// Sets every non-empty patch's values to its owner cells' values.
template <class T>
void extrapolate_boundary(VolField<T>& f);

extern template VolField<scalar> calculated_field<scalar>(std::string, const PolyMesh&, std::vector<scalar>, DimensionSet);
extern template VolField<Vec3> calculated_field<Vec3>(std::string, const PolyMesh&, std::vector<Vec3>, DimensionSet);
extern template void extrapolate_boundary<scalar>(VolField<scalar>&);
extern template void extrapolate_boundary<Vec3>(VolField<Vec3>&);

}  // namespace froude
