#include "froude/core/turbulence/turbulence_inlets.hpp"

#include <cmath>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/util/param_schema.hpp"

namespace froude {

TurbulenceInlet::TurbulenceInlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells, Kind kind)
    : Mixed<scalar>(mesh, patch, params), kind_(kind) {
    const char* key = kind == Kind::intensity_k ? "intensity" : "mixingLength";
    const Entry& e = params.at(key);
    coeff_ = e.get<scalar>();
    if (!(coeff_ > 0)) e.fail(std::string(key) + " must be positive", kind == Kind::intensity_k ? "a fraction, e.g. 0.05" : "a length in m");
    if (const Entry* c = params.find("Cmu")) Cmu_ = c->get<scalar>();
    field_ = params.get_or<std::string>(kind == Kind::intensity_k ? "U" : "k", kind == Kind::intensity_k ? "U" : "k");
    if (const Entry* phi = params.find("phi")) phi->get<std::string>();
    init_values(params, cells, false);
}

void TurbulenceInlet::evaluate(std::span<const scalar> cells, const BcContext& ctx) {
    const auto phi = ctx.patch_flux(patch());
    if (phi.size() == size()) {
        for (std::size_t i = 0; i < size(); ++i) fraction_[i] = phi[i] < 0 ? 1.0 : 0.0;
    }
    const auto p = static_cast<std::size_t>(patch_index());
    if (kind_ == Kind::intensity_k) {
        if (ctx.U) {
            const auto Up = ctx.U->boundary(p).values();
            for (std::size_t i = 0; i < size(); ++i) ref_value_[i] = 1.5 * coeff_ * coeff_ * dot(Up[i], Up[i]);
        }
    } else if (const VolField<scalar>* k = ctx.scalar_field ? ctx.scalar_field(field_) : nullptr) {
        const auto kp = k->boundary(p).values();
        for (std::size_t i = 0; i < size(); ++i) {
            ref_value_[i] = kind_ == Kind::mixing_length_epsilon ? std::pow(Cmu_, 0.75) * std::pow(kp[i], 1.5) / coeff_
                                                                 : std::sqrt(kp[i]) / (std::pow(Cmu_, 0.25) * coeff_);
        }
    }
    Mixed<scalar>::evaluate(cells, ctx);
}

void register_turbulence_inlets(BcRegistries& r) {
    using Kind = TurbulenceInlet::Kind;
    auto add = [&](const char* name, Kind kind, ParamSchema schema) {
        r.scalar_bcs.add(name,
                         [kind](const PolyMesh& m, label p, const Dict& d, std::span<const scalar> cells) -> std::unique_ptr<BoundaryCondition<scalar>> {
                             return std::make_unique<TurbulenceInlet>(m, p, d, cells, kind);
                         },
                         std::move(schema.optional("value", ParamKind::field, "cell values", "initial face values")
                                       .optional("phi", ParamKind::word, "phi", "name of the flux")));
    };
    add("turbulentIntensityKineticEnergyInlet", Kind::intensity_k,
        ParamSchema("turbulentIntensityKineticEnergyInlet", "k = 3/2 (I |U|)^2 on inflow, zero gradient on outflow")
            .required("intensity", ParamKind::number, "turbulence intensity I (fraction of |U|)")
            .optional("U", ParamKind::word, "U", "name of the velocity"));
    add("turbulentMixingLengthDissipationRateInlet", Kind::mixing_length_epsilon,
        ParamSchema("turbulentMixingLengthDissipationRateInlet", "epsilon = Cmu^3/4 k^3/2 / L on inflow, zero gradient on outflow")
            .required("mixingLength", ParamKind::number, "mixing length L", "m")
            .optional("Cmu", ParamKind::number, "0.09", "model coefficient")
            .optional("k", ParamKind::word, "k", "name of the kinetic energy"));
    add("turbulentMixingLengthFrequencyInlet", Kind::mixing_length_omega,
        ParamSchema("turbulentMixingLengthFrequencyInlet", "omega = sqrt(k) / (Cmu^1/4 L) on inflow, zero gradient on outflow")
            .required("mixingLength", ParamKind::number, "mixing length L", "m")
            .optional("Cmu", ParamKind::number, "0.09", "model coefficient")
            .optional("k", ParamKind::word, "k", "name of the kinetic energy"));
}

}  // namespace froude
