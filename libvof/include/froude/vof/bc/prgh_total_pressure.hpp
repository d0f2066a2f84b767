#pragma once
// prghTotalPressure: p_rgh from a prescribed total pressure p0,
//     p_rgh = p0 - 0.5 rho |U|^2 (where the flux enters, phi < 0) - rho gh,
// the two-phase counterpart of totalPressure (OpenFOAM's prghTotalPressure; p0 in Pa): an open
// boundary (atmosphere) through which air may leave and enter.
#include "froude/core/bc/fixed_value.hpp"

namespace froude {

class PrghTotalPressure : public FixedValue<scalar> {
public:
    PrghTotalPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void evaluate(std::span<const scalar> cells, const BcContext& ctx) override;

private:
    std::vector<scalar> p0_;
};

}  // namespace froude
