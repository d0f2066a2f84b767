#pragma once
// prghPressure: p_rgh from a prescribed static pressure p on the patch,
//     p_rgh = p - rho gh,   gh = g . Cf - ghRef,
// rho the mixture density on the faces (OpenFOAM's prghPressure; `p` per face in Pa).
#include "froude/core/bc/fixed_value.hpp"

namespace froude {

class PrghPressure : public FixedValue<scalar> {
public:
    PrghPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void evaluate(std::span<const scalar> cells, const BcContext& ctx) override;

private:
    std::vector<scalar> p_;
};

}  // namespace froude
