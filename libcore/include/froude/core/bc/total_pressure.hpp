#pragma once
// totalPressure: p = p0 - 0.5 rho |U|^2 on faces where the flux enters (phi < 0), p = p0 where it
// leaves; U, phi and (for a pressure in Pa: two-phase solvers) rho from the update context, rho = 1
// without (kinematic pressure). `p0` is the total pressure per face. Compressible forms (psi,
// gamma) arrive with the solvers that need them.
#include "froude/core/bc/fixed_value.hpp"

namespace froude {

class TotalPressure : public FixedValue<scalar> {
public:
    TotalPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void evaluate(std::span<const scalar> cells, const BcContext& ctx) override;

private:
    std::vector<scalar> p0_;
};

}  // namespace froude
