#pragma once
// OpenFOAM's meanVelocityForce: the uniform pressure gradient, along Ubar, that keeps the volume-averaged
// velocity of the selected cells at |Ubar| (a periodic channel or pipe driven at a fixed flow rate):
//     momentumSource { type meanVelocityForce; selectionMode all; fields (U); Ubar (0.1335 0 0); relaxation 1; }
// Each iteration the momentum equation gets the source d G (d = Ubar/|Ubar|, G the gradient so far); after
// the pressure correction (and after the predictor) the average velocity along d is compared with |Ubar| and
// the difference removed by the increment dG = relaxation (|Ubar| - <U.d>) / <1/A>, U += d dG/A cell by
// cell, with <> volume averages over the selection and A the relaxed momentum equation's diagonal (seen in
// constrain). The increment joins G at the next equation. The log reads
//     Pressure gradient source: uncorrected Ubar = 0.1334, pressure gradient = 0.0001565
// and each write time holds <time>/uniform/<name>Properties (gradient G), read back at the start as
// OpenFOAM does; the restart file keeps G at full precision. Kinematic only (flow), as OpenFOAM's.
#include "froude/core/sources/cell_selection.hpp"
#include "froude/core/sources/fv_source.hpp"

namespace froude {

class MeanVelocityForce final : public FvSource {
public:
    MeanVelocityForce(const SourceContext& ctx, const std::string& name, const Dict& dict);
    std::string type() const override { return "meanVelocityForce"; }
    void add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const override;
    void constrain(const FvMatrix<Vec3>& eqn) override;
    void correct(VolField<Vec3>& U) override;
    std::vector<NamedArray> state() const override;
    void restore_state(const TimeData& data) override;
    void write_state(const std::filesystem::path& time_dir) const override;
    std::vector<std::string> summary() const override;

    /// The driving gradient G (kinematic, m/s^2) the next equation gets.
    scalar gradient() const { return gradient_ + increment_; }

private:
    const Dict& dict_;
    const Communicator& comm_;
    Log& log_;
    CellSelection cells_;
    Vec3 direction_;
    scalar ubar_ = 0;         ///< |Ubar|
    scalar relaxation_ = 1;
    scalar gradient_ = 0;     ///< G up to the last equation
    scalar increment_ = 0;    ///< dG from the last correction, added to G when the next equation is built
    std::vector<scalar> rA_;  ///< 1/A of the selected cells, from the last relaxed equation
};

}  // namespace froude
