#pragma once
// A sponge layer (the numerical beach of the ship-in-waves studies): in its slab (absorption_zone.hpp) the
// momentum sink
//     f = -rho a_s xi^2 (U - U_ref),   xi = (x - origin) . direction / length in (0, 1]
// grows from nothing at the inner edge to rho a_s (U - U_ref) at the boundary, so waves running in lose their
// energy before they can reflect. Implicit (it adds rho a_s xi^2 V to the diagonal), so the pressure equation
// sees it. Keys:
//     spongeOutlet
//     {
//         type        spongeLayer;
//         origin      (14.1 0 0);   // the inner edge
//         direction   (1 0 0);      // towards the boundary
//         length      4.7;          // m (1.5 wavelengths is the usual)
//         coefficient 10;           // a_s (1/s)
//         Uref        (0 0 0);      // the current the flow relaxes to (optional, default 0)
//         fields      (U);          // optional, default (U)
//     }
// In a kinematic equation (no density given) the sink is a_s xi^2 (U - U_ref).
#include "froude/core/sources/fv_source.hpp"
#include "froude/vof/sources/absorption_zone.hpp"

namespace froude::vof {

class SpongeLayer final : public FvSource {
public:
    SpongeLayer(const SourceContext& ctx, const std::string& name, const Dict& dict);
    std::string type() const override { return "spongeLayer"; }
    void add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const override;
    std::vector<std::string> summary() const override;

private:
    AbsorptionZone zone_;
    scalar coefficient_ = 0;
    Vec3 U_ref_{};
    std::vector<Vec3> target_;   ///< U_ref for each zone cell (add_relaxation's target)
};

}  // namespace froude::vof
