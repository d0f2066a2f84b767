#pragma once
// Wave generation and absorption on one boundary patch, as OpenFOAM's wave models (waveVelocity / waveAlpha
// with constant/waveProperties) do it, with one paddle:
//   - a local frame: x the patch's inward normal, z up (against gravity), y = z x x; the wave is evaluated
//     at the patch centre, the bed at the patch's lowest point;
//   - the still-water depth: waterDepthRef or waterDepth from waveProperties, else measured at the start from
//     the phase fraction of the cells next to the patch, h = sum(alpha |S|) zSpan / sum(|S|);
//   - per face the wetted fraction of its height below the target level h + eta(t) (the phase fraction), and
//     the velocity (times that fraction) at the face centre, or at the still-water level for faces above it
//     (no stretching above the mean level, as OpenFOAM);
//   - returnFlow (Froude's): a uniform return current U_r = M / h against the waves' mean mass flux M through the
//     paddle (the Stokes drift the prescribed kinematics carry in), so that a closed tank keeps its volume;
//   - activeAbsorption: the horizontal velocity corrected by (eta_target - eta_measured) sqrt(g / h_measured)
//     (shallow-water theory), so waves reflected back to the paddle leave; the model shallowWaterAbsorption
//     (an outlet) does only that, towards the still-water level. Both assume shallow water: a warning says so
//     when kh > pi/10.
// Computed once per time value.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "froude/core/bc/boundary_condition.hpp"
#include "froude/vof/waves/wave_theory.hpp"

namespace froude::vof {

class WavePatch {
public:
    /// Reads constant/waveProperties/<patch name> through ctx.case_dict; `restored_depth` from a restart.
    WavePatch(const PolyMesh& mesh, const Patch& patch, const BcContext& ctx, std::optional<scalar> restored_depth);

    void update(const BcContext& ctx);
    /// The time of the last update (a restart continues from it without recomputing: absorption measured
    /// the level at a moment of that step the restart cannot reproduce).
    double updated_at() const { return updated_at_; }
    void set_updated_at(double t) { updated_at_ = t; }
    const std::vector<scalar>& alpha() const { return alpha_; }
    const std::vector<Vec3>& U() const { return U_; }
    scalar depth() const { return depth_; }
    const WaveTheory* theory() const { return theory_.get(); }
    /// The level (m above the bed) measured from the phase fraction next to the patch.
    scalar measured_level(const BcContext& ctx) const;
    /// The return current returnFlow subtracts (m/s; 0 without it).
    scalar return_speed() const { return return_speed_; }

private:
    /// The waves' period-mean flux per unit width through the paddle (m^2/s), the current left out.
    scalar mean_wave_flux() const;
    const PolyMesh& mesh_;
    const Patch& patch_;
    const Dict* dict_ = nullptr;
    std::string alpha_name_;
    std::unique_ptr<WaveTheory> theory_;
    bool absorbing_only_ = false, active_absorption_ = false;
    Vec3 ex_, ey_, ez_;
    scalar g_ = 9.81;
    scalar x_paddle_ = 0, y_paddle_ = 0, z_span_ = 0, z_min0_ = 0;
    std::vector<scalar> z_, z_min_, z_max_;   // local heights of face centres and face extents
    scalar depth_ = 0;
    scalar return_speed_ = 0;
    double updated_at_ = -1e300;
    std::vector<scalar> alpha_;
    std::vector<Vec3> U_;
};

}  // namespace froude::vof
