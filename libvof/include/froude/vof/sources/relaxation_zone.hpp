#pragma once
// A relaxation zone (Jacobsen, Fuhrman & Fredsoe 2012, waves2Foam): in its slab (absorption_zone.hpp) the
// solution is blended towards a target each step,
//     phi <- w phi + (1 - w) phi_target,   w(xi) = 1 - (exp(xi^3.5) - 1) / (e - 1),
// w = 1 at the inner edge (xi = 0, the computed solution) and 0 at the boundary (xi = 1, the target). The
// target is the wave of an entry of constant/waveProperties (`waves inlet;`: a generating zone) or calm
// water (no `waves`: an absorbing zone). The phase fraction is blended after its solve; the velocity through
// the implicit momentum source -rho c (U - U_target) with c = (1 - w) / (w dt), the same blend for the time
// derivative alone but seen by the pressure equation (w is kept >= 0.01 so the matrix stays well scaled).
// The target alpha is the exact volume fraction of the cell below the target surface; the target velocity
// that of the wave at the cell centre (at the surface above it) times that fraction. The frame: x, y
// horizontal in the mesh's axes, z up against gravity (which must point along -z), the still water at
// z = seaLevel over a depth waterDepth. Keys:
//     outletRelaxation
//     {
//         type        relaxationZone;
//         origin      (14.1 0 0);   direction (1 0 0);   length 4.7;
//         alpha       alpha.water;  // default
//         waterDepth  1.6;          // m
//         seaLevel    0;            // z of the still-water level (default 0)
//         waves       inlet;        // optional: the waveProperties entry of the target waves
//     }
#include <memory>

#include "froude/core/sources/fv_source.hpp"
#include "froude/vof/sources/absorption_zone.hpp"
#include "froude/vof/waves/wave_theory.hpp"

namespace froude::vof {

class RelaxationZone final : public FvSource {
public:
    RelaxationZone(const SourceContext& ctx, const std::string& name, const Dict& dict);
    std::string type() const override { return "relaxationZone"; }
    void add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const override;
    void correct(VolField<scalar>& alpha) override;
    std::vector<std::string> summary() const override;

private:
    /// The targets at the current time (computed once per time value).
    void update_target() const;
    const FvContext& fv_;
    AbsorptionZone zone_;
    std::unique_ptr<WaveTheory> waves_;
    std::string waves_name_;
    scalar sea_level_ = 0, depth_ = 0;
    std::vector<scalar> weight_;           ///< w per zone cell
    std::vector<scalar> z_min_, z_max_;    ///< each zone cell's vertical extent
    mutable double target_time_ = -1e300;
    mutable std::vector<scalar> alpha_target_;
    mutable std::vector<Vec3> U_target_;
};

}  // namespace froude::vof
