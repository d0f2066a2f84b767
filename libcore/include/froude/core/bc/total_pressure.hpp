#pragma once
// totalPressure (incompressible, kinematic): p = p0 - 0.5 |U|^2 on faces where the flux enters
// (phi < 0), p = p0 where it leaves; U and phi from the update context. `p0` is the total
// pressure per face. Compressible forms (rho, psi, gamma) arrive with the solvers that need them.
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
