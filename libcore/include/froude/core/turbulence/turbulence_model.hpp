#pragma once
// Turbulence models for incompressible solvers, selected as OpenFOAM selects them from
// constant/turbulenceProperties:
//     simulationType  laminar | RAS;
//     RAS { RASModel kEpsilon; turbulence on; printCoeffs on; kEpsilonCoeffs { Cmu 0.09; } }
// A model gives the momentum equation its stress term (OpenFOAM's divDevSigma)
//     - laplacian(nuEff, U) - div(nuEff dev2(T(grad U))),   nuEff = nu + nut,
// and after each pressure correction solves its own transport equations (correct()). The fields
// it owns (k, epsilon, omega, nut) are read from the start time and written with the solver's.
// Registered models: laminar, kEpsilon, kOmegaSST (registry below); an unknown name lists them.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/fvm/fv_matrix.hpp"
#include "froude/core/io/case.hpp"
#include "froude/core/output/field_data.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

/// What a model is built from. All references must outlive the model.
struct TurbulenceContext {
    Case& cs;
    const FvContext& fv;
    /// The equation relaxation factor of a field (fvSolution's relaxationFactors; `final`: the
    /// Final one), nullopt if not relaxed.
    std::function<std::optional<scalar>(const std::string& field, bool final)> relaxation;
    const BcRegistries& bcs;
    const VolField<Vec3>& U;
    const SurfaceField<scalar>& phi;
    scalar nu;                     ///< kinematic viscosity of the fluid (where it is uniform)
    std::string time_name;         ///< where the fields are read
    Log& log;
    /// The laminar viscosity per cell and face where it varies (a two-phase mixture's nu, kept
    /// current by the solver); null: `nu` everywhere.
    const VolField<scalar>* nu_field = nullptr;
};

/// Records one solve of a field (its reports) in the solver's residual history and log.
using SolveRecorder = std::function<void(const std::vector<SolveReport>&, const std::string&)>;

class TurbulenceModel {
public:
    explicit TurbulenceModel(const TurbulenceContext& ctx);
    virtual ~TurbulenceModel() = default;
    TurbulenceModel(const TurbulenceModel&) = delete;
    TurbulenceModel& operator=(const TurbulenceModel&) = delete;

    /// The model's name as selected (laminar, kEpsilon, kOmegaSST).
    virtual std::string type() const = 0;
    /// The momentum equation's stress term for U (see above).
    virtual FvMatrix<Vec3> div_dev_sigma(VolField<Vec3>& U) const = 0;
    /// Keeps the old-time levels the ddt schemes of the model's fields need (start of a time step).
    virtual void start_step() {}
    /// After the mesh moved: the wall distances again, the fields' boundary geometry, and on an overset
    /// mesh the cells a grid uncovered (and their old levels) from their donors.
    virtual void mesh_moved();
    /// Solves the model's equations with the current U and phi, then updates nut; `final`: PIMPLE's
    /// final outer iteration (the Final solver controls and relaxation factors).
    virtual void correct(const SolveRecorder& record, bool final) {
        (void)record;
        (void)final;
    }
    /// The fields the model owns, to write, probe and restart (empty for laminar).
    virtual std::vector<VolField<scalar>*> fields() { return {}; }
    /// nuEff = nu + nut on the faces of patch p.
    virtual std::vector<scalar> nu_eff_patch(std::size_t p) const;
    /// The eddy viscosity, or null for laminar flow (a two-phase solver forms rho nuEff from it).
    virtual const VolField<scalar>* nut() const { return nullptr; }
    /// y+ on the faces of wall patch p: its nut wall function's, else y sqrt(nuEff |dU/dn|) / nu
    /// (y the wall cell's distance, as OpenFOAM's yPlus function object).
    virtual std::vector<scalar> y_plus(std::size_t p) const;
    /// The wall shear stress on the faces of patch p, kinematic (m^2/s^2), as OpenFOAM's
    /// wallShearStress: -n . R with R = -nuEff dev(twoSymm(grad U)) and grad U on the face
    /// corrected to the condition's normal gradient; `gradU` the cell gradient (grad(U)).
    std::vector<Vec3> wall_shear_stress(std::size_t p, std::span<const Tensor> gradU) const;
    const TurbulenceContext& context() const { return ctx_; }
    /// `turbulence off`: correct() is not to be called; the fields keep their values.
    void disable() { enabled_ = false; }
    bool enabled() const { return enabled_; }
    /// Takes back fields written by an earlier run (restart).
    void restore(const std::vector<FieldData>& fields);
    /// Throws NumericalError if a field is not finite.
    void check_finite();

protected:
    /// After restore(): what the model derives from its fields (nuEff) made current again.
    virtual void restored() {}
    /// The wall distance wall functions use on patch p's faces (near_wall_distance()).
    std::span<const scalar> patch_y(std::size_t p) const;
    /// The laminar viscosity in cell c, and on the faces of patch p.
    scalar nu_cell(std::size_t c) const { return ctx_.nu_field ? ctx_.nu_field->cells()[c] : ctx_.nu; }
    std::vector<scalar> nu_patch(std::size_t p) const;
    TurbulenceContext ctx_;
    bool enabled_ = true;
    std::vector<scalar> y_wall_all_;  ///< per boundary face (index f - n_internal_faces)
};

/// Factory arguments: the context and the RAS (or laminar) dictionary.
using TurbulenceRegistry = Registry<TurbulenceModel, const TurbulenceContext&, const Dict&>;

/// laminar, kEpsilon, kOmegaSST.
void register_turbulence_models(TurbulenceRegistry& r);

/// The model constant/turbulenceProperties selects (laminar if the case has no such file),
/// logging the selection as OpenFOAM does.
std::unique_ptr<TurbulenceModel> make_turbulence_model(const TurbulenceContext& ctx);

}  // namespace froude
