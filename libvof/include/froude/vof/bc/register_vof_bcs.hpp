#pragma once
// The boundary conditions of free-surface flow, added to libcore's registries: for p_rgh
// prghPressure and prghTotalPressure; for the phase fraction variableHeightFlowRate and
// constantAlphaContactAngle; for the velocity variableHeightFlowRateInletVelocity and
// outletPhaseMeanVelocity. Also `mixed` lives in libcore; these add to it.
#include "froude/core/bc/register_bcs.hpp"

namespace froude {

void register_vof_bcs(BcRegistries& r);

}  // namespace froude
