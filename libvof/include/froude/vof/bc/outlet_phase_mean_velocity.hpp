#pragma once
// outletPhaseMeanVelocity: an outlet velocity that keeps the mean outflow velocity of the water,
// sum(alpha U_n |S_f|) / sum(alpha |S_f|), at `Umean` (a Function1 of time, m/s), so the water
// level at the outlet settles where the inflow puts it (towing-tank cases; OpenFOAM's condition of
// that name). Mixed: with U_zg the cells' velocity and its phase mean Uzg_m,
//     Uzg_m >= Umean:  refValue 0,                      valueFraction 1 - Umean / Uzg_m,
//     otherwise:       refValue (Umean + Uzg_m) n,       valueFraction 1 - Uzg_m / Umean,
// the sums over the whole patch (all processes); `alpha` names the phase fraction.
#include <memory>

#include "froude/core/bc/mixed.hpp"
#include "froude/core/field/function1.hpp"

namespace froude {

class OutletPhaseMeanVelocity : public Mixed<Vec3> {
public:
    OutletPhaseMeanVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells);
    void evaluate(std::span<const Vec3> cells, const BcContext& ctx) override;

private:
    std::unique_ptr<Function1<scalar>> u_mean_;
};

}  // namespace froude
