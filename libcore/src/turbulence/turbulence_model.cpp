#include "froude/core/turbulence/turbulence_model.hpp"

#include <cmath>

#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/linear/cell_coupling.hpp"
#include "froude/core/output/restart_data.hpp"
#include "froude/core/turbulence/k_epsilon.hpp"
#include "froude/core/turbulence/k_omega_sst.hpp"
#include "froude/core/turbulence/wall_distance.hpp"

namespace froude {

namespace {

/// Laminar flow (OpenFOAM's laminar Stokes model): nuEff = nu.
class Laminar : public TurbulenceModel {
public:
    using TurbulenceModel::TurbulenceModel;
    std::string type() const override { return "laminar"; }
    FvMatrix<Vec3> div_dev_sigma(VolField<Vec3>& U) const override {
        auto m = -fvm::laplacian(ctx_.fv, ctx_.nu, U, "laplacian(nuEff,U)");
        auto d = fvc::div_dev2_transpose(ctx_.fv, ctx_.nu, U, "grad(U)", "div((nuEff*dev2(T(grad(U)))))");
        for (auto& v : d) v = -v;
        m.add_source(d);
        return m;
    }
};

template <class Model>
void add(TurbulenceRegistry& r, const std::string& name, const std::string& help) {
    r.add(name, [](const TurbulenceContext& ctx, const Dict& d) -> std::unique_ptr<TurbulenceModel> { return std::make_unique<Model>(ctx, d); },
          ParamSchema(name, help));
}

}  // namespace

void register_turbulence_models(TurbulenceRegistry& r) {
    r.add("laminar", [](const TurbulenceContext& ctx, const Dict&) -> std::unique_ptr<TurbulenceModel> { return std::make_unique<Laminar>(ctx); },
          ParamSchema("laminar", "no turbulence model (Stokes stress)"));
    add<KEpsilon>(r, "kEpsilon", "standard k-epsilon (Launder & Spalding)");
    add<KOmegaSST>(r, "kOmegaSST", "Menter's SST k-omega, 2003 form");
}

std::unique_ptr<TurbulenceModel> make_turbulence_model(const TurbulenceContext& ctx) {
    TurbulenceRegistry registry("RAS turbulence model");
    register_turbulence_models(registry);
    // OpenFOAM's wall-distance method choice: the distance is exact here, whatever is named.
    if (ctx.cs.has_file("system/fvSchemes")) {
        if (const Dict* wd = ctx.cs.dict("system/fvSchemes").sub_or_null("wallDist")) {
            wd->get_choice("method", {"meshWave", "meshWaveFrozen", "Poisson", "advectionDiffusion", "exact"});
            wd->mark_all_read();
        }
    }
    if (!ctx.cs.has_file("constant/turbulenceProperties")) return std::make_unique<Laminar>(ctx);
    const Dict& tp = ctx.cs.dict("constant/turbulenceProperties");
    const std::string sim = tp.get_choice("simulationType", {"laminar", "RAS"});
    ctx.log.line("Selecting turbulence model type " + sim);
    if (sim == "laminar") {
        static const Dict none;
        const Dict* l = tp.sub_or_null("laminar");
        if (l) {
            l->get_choice_or("laminarModel", {"Stokes"}, "Stokes");
            l->mark_all_read();
        }
        ctx.log.line("Selecting laminar stress model Stokes");
        return registry.create("laminar", tp.at("simulationType"), ctx, l ? *l : none);
    }
    const Dict& ras = tp.sub("RAS");
    const Entry* name = ras.find("RASModel");
    if (!name) name = &ras.at("model");
    const std::string model = name->get<std::string>();
    if (model == "laminar") name->fail("'laminar' is a simulationType, not a RAS model", "kEpsilon or kOmegaSST");
    ctx.log.line("Selecting RAS turbulence model " + model);
    auto m = registry.create(model, *name, ctx, ras);
    if (!ras.get_or<bool>("turbulence", true)) {
        ctx.log.line("turbulence off: the model's fields keep their initial values and nut its initial value");
        m->disable();
    }
    return m;
}

TurbulenceModel::TurbulenceModel(const TurbulenceContext& ctx) : ctx_(ctx), y_wall_all_(near_wall_distance(ctx.fv.mesh())) {}

void TurbulenceModel::mesh_moved() {
    y_wall_all_ = near_wall_distance(ctx_.fv.mesh());
    const CellCoupling* c = ctx_.fv.cell_coupling();
    for (VolField<scalar>* f : fields()) {
        f->geometry_changed();
        if (c) fill_uncovered_levels(*c, *f);
    }
}

std::span<const scalar> TurbulenceModel::patch_y(std::size_t p) const {
    const PolyMesh& mesh = ctx_.fv.mesh();
    const Patch& patch = mesh.patches()[p];
    return std::span<const scalar>(y_wall_all_).subspan(static_cast<std::size_t>(patch.start - mesh.n_internal_faces()),
                                                        static_cast<std::size_t>(patch.size));
}

std::vector<scalar> TurbulenceModel::nu_patch(std::size_t p) const {
    const auto n = static_cast<std::size_t>(ctx_.fv.mesh().patches()[p].size);
    if (ctx_.nu_field) {
        const auto v = ctx_.nu_field->boundary(p).values();
        if (v.size() == n) return {v.begin(), v.end()};
        // (an empty patch holds no values: the owner cells' then)
        std::vector<scalar> c(n);
        const auto start = static_cast<std::size_t>(ctx_.fv.mesh().patches()[p].start);
        for (std::size_t i = 0; i < n; ++i) c[i] = nu_cell(static_cast<std::size_t>(ctx_.fv.mesh().owner()[start + i]));
        return c;
    }
    return std::vector<scalar>(n, ctx_.nu);
}

std::vector<scalar> TurbulenceModel::nu_eff_patch(std::size_t p) const { return nu_patch(p); }

std::vector<scalar> TurbulenceModel::y_plus(std::size_t p) const {
    const auto y = patch_y(p);
    const auto nu_eff = nu_eff_patch(p);
    const auto nu = nu_patch(p);
    const auto sn = ctx_.U.boundary(p).sn_grad(ctx_.U.cells());
    std::vector<scalar> yp(sn.size());
    for (std::size_t i = 0; i < yp.size(); ++i) yp[i] = y[i] * std::sqrt(nu_eff[i] * mag(sn[i])) / nu[i];
    return yp;
}

std::vector<Vec3> TurbulenceModel::wall_shear_stress(std::size_t p, std::span<const Tensor> gradU) const {
    const PolyMesh& mesh = ctx_.fv.mesh();
    const Patch& patch = mesh.patches()[p];
    const auto nu_eff = nu_eff_patch(p);
    const auto sn = ctx_.U.boundary(p).sn_grad(ctx_.U.cells());
    const auto own = mesh.owner();
    std::vector<Vec3> tau(sn.size());
    for (std::size_t i = 0; i < tau.size(); ++i) {
        const std::size_t f = static_cast<std::size_t>(patch.start) + i;
        const Vec3 n = mesh.face_areas()[f] / mesh.face_mag_areas()[f];
        const Tensor& gP = gradU[static_cast<std::size_t>(own[f])];
        const Tensor g = gP + outer(n, sn[i] - dot(n, gP));
        tau[i] = nu_eff[i] * dot(n, dev(two_symm(g)));
    }
    return tau;
}

void TurbulenceModel::restore(const std::vector<FieldData>& data) {
    for (VolField<scalar>* f : fields()) {
        for (const FieldData& d : data) {
            if (d.name == f->name()) assign_values(*f, d);
        }
    }
    restored();
}

void TurbulenceModel::check_finite() {
    for (const VolField<scalar>* f : fields()) {
        const auto v = f->cells();
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i])) {
                throw NumericalError("the solution diverged: " + f->name() + " is not finite in cell " + std::to_string(i) + " at time " +
                                     ctx_.fv.time().name() + " (the last written time is kept; reduce deltaT or the relaxation factors)");
            }
        }
    }
}

}  // namespace froude
