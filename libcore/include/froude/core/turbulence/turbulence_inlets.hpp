#pragma once
// Inlet conditions of the turbulence fields, by OpenFOAM name. Each fixes its value where the flux
// enters and has zero gradient where it leaves (OpenFOAM's inletOutlet family):
//   turbulentIntensityKineticEnergyInlet      k = 3/2 (I |U_p|)^2      (intensity I, U the patch velocity)
//   turbulentMixingLengthDissipationRateInlet epsilon = Cmu^3/4 k^3/2 / L
//   turbulentMixingLengthFrequencyInlet       omega = sqrt(k) / (Cmu^1/4 L)   (mixingLength L)
// k and U come from the solver's fields through the update context.
#include "froude/core/bc/mixed.hpp"
#include "froude/core/bc/register_bcs.hpp"

namespace froude {

class TurbulenceInlet : public Mixed<scalar> {
public:
    enum class Kind { intensity_k, mixing_length_epsilon, mixing_length_omega };
    TurbulenceInlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells, Kind kind);
    void evaluate(std::span<const scalar> cells, const BcContext& ctx) override;
    bool assignable() const override { return true; }

private:
    Kind kind_;
    scalar coeff_ = 0;  ///< intensity, or mixing length
    scalar Cmu_ = 0.09;
    std::string field_;  ///< U or k
};

void register_turbulence_inlets(BcRegistries& r);

}  // namespace froude
