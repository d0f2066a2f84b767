#include "froude/core/turbulence/turbulence_model.hpp"

#include <cmath>

#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/output/restart_data.hpp"
#include "froude/core/turbulence/k_epsilon.hpp"
#include "froude/core/turbulence/k_omega_sst.hpp"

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

void TurbulenceModel::restore(const std::vector<FieldData>& data) {
    for (VolField<scalar>* f : fields()) {
        for (const FieldData& d : data) {
            if (d.name == f->name()) assign_values(*f, d);
        }
    }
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
