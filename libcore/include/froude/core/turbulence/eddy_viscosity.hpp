#pragma once
// What the RAS eddy-viscosity models share (OpenFOAM's eddyViscosity + RASModel): the nut field
// and nuEff, the stress term, the coefficients from the RAS dictionary (`<model>Coeffs`, or the
// RAS dictionary itself, as OpenFOAM's optionalSubDict), bounding, the wall treatment through the
// wall functions on nut and on the model's scale-determining field (epsilon or omega), and the
// pieces of a transport equation every model solves the same way.
#include <map>
#include <optional>

#include "froude/core/turbulence/turbulence_model.hpp"
#include "froude/core/turbulence/wall_functions.hpp"

namespace froude {

class EddyViscosityModel : public TurbulenceModel {
public:
    FvMatrix<Vec3> div_dev_sigma(VolField<Vec3>& U) const override;
    std::vector<scalar> nu_eff_patch(std::size_t p) const override;
    std::vector<scalar> y_plus(std::size_t p) const override;
    const VolField<scalar>* nut() const override;

protected:
    /// Reads nut; `coefficients` are the model's names and defaults, overridable in the dictionary.
    EddyViscosityModel(const TurbulenceContext& ctx, const Dict& ras, const std::string& type,
                       const std::vector<std::pair<std::string, scalar>>& coefficients);

    /// A field of the model read from the start time; a missing file is an error with an example.
    VolField<scalar> read_field(const std::string& name, const char* dims, const char* example_value) const;
    scalar coeff(const std::string& name) const { return coeffs_.at(name); }
    /// Where the coefficients are: `<model>Coeffs`, or the RAS dictionary itself (OpenFOAM's optionalSubDict).
    const Dict& coeff_dict() const;
    /// The RAS dictionary's optional switch (F3 of kOmegaSST), logged with the coefficients.
    bool coeff_switch(const std::string& name, bool fallback);
    /// Prints `<model>Coeffs { ... }` when printCoeffs is on.
    void print_coeffs();

    /// nu + nut / sigma on cells and faces (a diffusivity D<field>Eff); sigma per cell.
    VolField<scalar> diffusivity(const std::string& name, std::span<const scalar> inv_sigma_cells,
                                 const std::function<scalar(std::size_t, std::size_t)>& inv_sigma_face) const;
    /// What the near-wall inputs of a patch point into.
    struct NearWallStore {
        std::vector<scalar> mag_grad_U, mag_U_p, nu;
    };
    /// Near-wall inputs of patch p (k may be empty), their per-face arrays held in `store`.
    NearWallInputs near_wall(std::size_t p, std::span<const scalar> k, NearWallStore& store) const;
    /// After the cells of nut are set: on patches without a nut wall function (and not coupled) the
    /// face value nut_f(k_f, second_f, owner cell) from the boundary values of k and of the model's
    /// second field; then the wall functions' values and nuEff.
    void finish_nut(const VolField<scalar>& k, const VolField<scalar>& second,
                    const std::function<scalar(scalar, scalar, std::size_t)>& nut_f);
    /// Updates the wall values of nut on patches with a nut wall function.
    void update_wall_nut(std::span<const scalar> k);
    /// Applies the epsilon/omega wall functions of `field`: sets the field and G in the wall cells
    /// (a cell's faces averaged) and returns those cells with their values (for set_values).
    std::pair<std::vector<label>, std::vector<scalar>> apply_cell_wall_functions(VolField<scalar>& field, std::span<const scalar> k,
                                                                                 std::span<scalar> G) const;
    /// OpenFOAM's bound(): where the field falls below `min_value` it takes the local face-area
    /// average of max(field, min_value) (non-positive cells) and at least min_value; logged.
    void bound(VolField<scalar>& field, scalar min_value) const;
    /// The context the turbulence fields' conditions update with (flux, U, and k/epsilon/omega/nut by name).
    BcContext bc_context() const;
    /// Relaxes, fixes `fixed` cells, solves and records one transport equation.
    void solve(FvMatrix<scalar>& eqn, const std::pair<std::vector<label>, std::vector<scalar>>& fixed, const SolveRecorder& record) const;
    /// Looks up every scheme and solver entry the transport equations of `fields` use (ddt, div,
    /// laplacian(D<f>Eff,<f>), and grad(<f>) with `gradients`), so that a missing one is reported
    /// before the first step.
    void declare_transport(std::initializer_list<VolField<scalar>*> fields, bool gradients) const;
    /// Keeps the old-time level of `fields` the ddt scheme needs.
    void store_old_times(std::initializer_list<VolField<scalar>*> fields) const;

    std::string type_;
    const Dict& ras_;
    std::map<std::string, scalar> coeffs_;
    std::vector<std::pair<std::string, std::string>> printed_;  ///< coefficients in order, as text
    VolField<scalar> nut_;
    VolField<scalar> nu_eff_;
    std::vector<const VolField<scalar>*> lookup_;  ///< fields the conditions may ask for by name
    bool final_ = false;  ///< the current correct() solves with the Final controls and relaxation
    scalar k_min_ = 1e-15, omega_min_ = 1e-15, epsilon_min_ = 1e-15;  ///< RASModel's kMin, ... (OpenFOAM's SMALL)
    /// Sets nuEff = nu + nut on cells and faces (after nut changed).
    void update_nu_eff();
    void restored() override { update_nu_eff(); }
};

}  // namespace froude
