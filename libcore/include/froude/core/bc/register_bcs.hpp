#pragma once
// The boundary conditions libcore provides, by OpenFOAM name, one registry per value type.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

struct BcRegistries {
    BcRegistry<scalar> scalar_bcs{"boundary condition"};
    BcRegistry<Vec3> vector_bcs{"boundary condition"};
    BcRegistry<SymmTensor> symm_tensor_bcs{"boundary condition"};
    BcRegistry<Tensor> tensor_bcs{"boundary condition"};

    template <class T>
    BcRegistry<T>& get() {
        if constexpr (std::is_same_v<T, scalar>) return scalar_bcs;
        else if constexpr (std::is_same_v<T, Vec3>) return vector_bcs;
        else if constexpr (std::is_same_v<T, SymmTensor>) return symm_tensor_bcs;
        else return tensor_bcs;
    }
    template <class T>
    const BcRegistry<T>& get() const {
        return const_cast<BcRegistries*>(this)->get<T>();
    }
};

/// Adds fixedValue, zeroGradient, fixedGradient, calculated, noSlip, slip, symmetry,
/// symmetryPlane, empty, inletOutlet and uniformFixedValue.
void register_bcs(BcRegistries& r);

}  // namespace froude
