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
    BcRegistry<T>& get() { return pick<T>(*this); }
    template <class T>
    const BcRegistry<T>& get() const { return pick<T>(*this); }

private:
    template <class T, class Self>
    static auto& pick(Self& self) {
        if constexpr (std::is_same_v<T, scalar>) return self.scalar_bcs;
        else if constexpr (std::is_same_v<T, Vec3>) return self.vector_bcs;
        else if constexpr (std::is_same_v<T, SymmTensor>) return self.symm_tensor_bcs;
        else return self.tensor_bcs;
    }
};

/// Adds fixedValue, zeroGradient, fixedGradient, calculated, noSlip, slip, symmetry,
/// symmetryPlane, empty, inletOutlet, outletInlet, mixed, uniformFixedValue; for vectors
/// movingWallVelocity, flowRateInletVelocity, pressureInletOutletVelocity; for scalars
/// totalPressure, fixedFluxPressure.
void register_bcs(BcRegistries& r);

}  // namespace froude
