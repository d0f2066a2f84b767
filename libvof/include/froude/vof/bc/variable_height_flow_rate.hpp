#pragma once
// variableHeightFlowRate, for the phase fraction on an inlet or outlet whose water level is free
// (OpenFOAM's variableHeightFlowRate): where the flux enters (phi < 0) the face takes the cell's
// fraction clipped to [lowerBound, upperBound] (0 below lowerBound, 1 above upperBound); where it
// leaves, zero gradient. A mixed condition.
#include "froude/core/bc/mixed.hpp"

namespace froude {

class VariableHeightFlowRate : public Mixed<scalar> {
public:
    VariableHeightFlowRate(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void evaluate(std::span<const scalar> cells, const BcContext& ctx) override;

private:
    scalar lower_ = 0, upper_ = 1;
};

}  // namespace froude
