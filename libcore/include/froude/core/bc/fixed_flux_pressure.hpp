#pragma once
// fixedFluxPressure: the pressure gradient on the patch is whatever makes the face flux from the
// pressure equation equal the flux the velocity condition prescribes,
//     snGrad(p) = (phiHbyA - S_f . U_b) / (|S_f| (1/A)_f),
// set by the pressure-velocity algorithm before each pressure solve (OpenFOAM's
// constrainPressure). `gradient` (default 0) is the value until then.
#include "froude/core/bc/fixed_gradient.hpp"

namespace froude {

class FixedFluxPressure : public FixedGradient<scalar> {
public:
    FixedFluxPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void set_gradient(std::vector<scalar> gradient);
};

}  // namespace froude
