#include "froude/core/turbulence/wall_functions.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/bc/zero_gradient.hpp"
#include "froude/core/turbulence/turbulence_inlets.hpp"
#include "froude/core/util/param_schema.hpp"

namespace froude {

namespace {

/// A coefficient of the condition, positive.
scalar coefficient(const Dict& params, const char* key, scalar fallback) {
    const Entry* e = params.find(key);
    if (!e) return fallback;
    const scalar v = e->get<scalar>();
    if (!(v > 0)) e->fail(std::string("the wall-function coefficient ") + key + " must be positive", "a positive number");
    return v;
}

/// OpenFOAM's wall functions act on wall patches only.
void require_wall(const PolyMesh& mesh, label patch, const Dict& params) {
    const Patch& p = mesh.patches()[static_cast<std::size_t>(patch)];
    if (p.type == "wall" || std::find(p.in_groups.begin(), p.in_groups.end(), "wall") != p.in_groups.end()) return;
    params.at("type").fail("a wall function on patch '" + p.name + "' of type '" + p.type + "'",
                           "a patch of type wall (constant/polyMesh/boundary)");
}

}  // namespace

scalar y_plus_lam(scalar kappa, scalar E) {
    scalar y = 11.0;
    for (int i = 0; i < 10; ++i) y = std::log(std::max(E * y, 1.0)) / kappa;
    return y;
}

WallFunctionCoeffs::WallFunctionCoeffs(const PolyMesh& mesh, label patch, const Dict& params)
    : Cmu(coefficient(params, "Cmu", 0.09)), kappa(coefficient(params, "kappa", 0.41)), E(coefficient(params, "E", 9.8)),
      y_plus_lam(froude::y_plus_lam(kappa, E)) {
    require_wall(mesh, patch, params);
}

NutWallFunction::NutWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedValue<scalar>(mesh, patch, params, cells), c_(mesh, patch, params) {
    if (!params.find("value")) values_.assign(size(), 0.0);
}

std::vector<scalar> NutWallFunction::y_plus(const NearWallInputs& in) const {
    const scalar Cmu25 = std::pow(c_.Cmu, 0.25);
    const auto own = mesh_.owner();
    const auto start = static_cast<std::size_t>(patch().start);
    std::vector<scalar> yp(size());
    for (std::size_t i = 0; i < yp.size(); ++i) yp[i] = Cmu25 * in.y[i] * std::sqrt(in.k[static_cast<std::size_t>(own[start + i])]) / in.nu[i];
    return yp;
}

std::vector<scalar> NutkWallFunction::compute(const NearWallInputs& in) const {
    const auto yp = y_plus(in);
    std::vector<scalar> nut(size(), 0.0);
    for (std::size_t i = 0; i < nut.size(); ++i) {
        if (yp[i] > c_.y_plus_lam) nut[i] = in.nu[i] * (yp[i] * c_.kappa / std::log(c_.E * yp[i]) - 1.0);
    }
    return nut;
}

std::vector<scalar> NutUSpaldingWallFunction::u_tau(const NearWallInputs& in) const {
    constexpr scalar tiny = 1e-150;  // OpenFOAM's ROOTVSMALL
    std::vector<scalar> ut(size(), 0.0);
    for (std::size_t i = 0; i < ut.size(); ++i) {
        const scalar nu = in.nu[i];
        scalar u = std::sqrt((in.nut_w[i] + nu) * in.mag_grad_U[i]);
        if (!(u > tiny)) continue;
        // OpenFOAM's iteration: at most 10 Newton steps, to a relative change of 1 %.
        for (int iter = 0; iter < 10; ++iter) {
            const scalar kUu = std::min(c_.kappa * in.mag_U_p[i] / u, 50.0);
            const scalar fkUu = std::exp(kUu) - 1 - kUu * (1 + 0.5 * kUu);
            const scalar f = -u * in.y[i] / nu + in.mag_U_p[i] / u + (fkUu - kUu * kUu * kUu / 6.0) / c_.E;
            const scalar df = in.y[i] / nu + in.mag_U_p[i] / (u * u) + kUu * fkUu / (c_.E * u);
            const scalar next = u + f / df;
            const scalar err = std::abs((u - next) / u);
            u = next;
            if (!(u > tiny) || err <= 0.01) break;
        }
        ut[i] = std::max(0.0, u);
    }
    return ut;
}

std::vector<scalar> NutUSpaldingWallFunction::compute(const NearWallInputs& in) const {
    const auto ut = u_tau(in);
    std::vector<scalar> nut(size());
    for (std::size_t i = 0; i < nut.size(); ++i) nut[i] = std::max(0.0, ut[i] * ut[i] / (in.mag_grad_U[i] + 1e-150) - in.nu[i]);
    return nut;
}

std::vector<scalar> NutUSpaldingWallFunction::y_plus(const NearWallInputs& in) const {
    auto yp = u_tau(in);
    for (std::size_t i = 0; i < yp.size(); ++i) yp[i] *= in.y[i] / in.nu[i];
    return yp;
}

std::vector<scalar> NutLowReWallFunction::compute(const NearWallInputs&) const { return std::vector<scalar>(size(), 0.0); }

std::vector<scalar> NutLowReWallFunction::y_plus(const NearWallInputs& in) const {
    std::vector<scalar> yp(size());
    for (std::size_t i = 0; i < yp.size(); ++i) yp[i] = in.y[i] * std::sqrt(in.nu[i] * in.mag_grad_U[i]) / in.nu[i];
    return yp;
}

CellValueWallFunction::CellValueWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedValue<scalar>(mesh, patch, params, cells), c_(mesh, patch, params) {
    set_face_values(cells);  // zero gradient on start-up, as OpenFOAM
}

void CellValueWallFunction::set_face_values(std::span<const scalar> cells) { values_ = patch_internal(cells); }

EpsilonWallFunction::EpsilonWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : CellValueWallFunction(mesh, patch, params, cells), low_re_correction_(params.get_or<bool>("lowReCorrection", false)) {}

void EpsilonWallFunction::contribute(const NearWallInputs& in, std::span<const scalar> weights, std::span<scalar> G,
                                     std::span<scalar> epsilon) const {
    const scalar Cmu25 = std::pow(c_.Cmu, 0.25), Cmu75 = std::pow(c_.Cmu, 0.75);
    const auto own = mesh_.owner();
    const auto start = static_cast<std::size_t>(patch().start);
    for (std::size_t i = 0; i < size(); ++i) {
        const auto c = static_cast<std::size_t>(own[start + i]);
        const scalar k = in.k[c], y = in.y[i], w = weights[i], nu = in.nu[i];
        const scalar y_plus = Cmu25 * y * std::sqrt(k) / nu;
        if (low_re_correction_ && y_plus < c_.y_plus_lam) {
            epsilon[c] += w * 2.0 * k * nu / (y * y);
            continue;
        }
        epsilon[c] += w * Cmu75 * std::pow(k, 1.5) / (c_.kappa * y);
        G[c] += w * (in.nut_w[i] + nu) * in.mag_grad_U[i] * Cmu25 * std::sqrt(k) / (c_.kappa * y);
    }
}

OmegaWallFunction::OmegaWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : CellValueWallFunction(mesh, patch, params, cells),
      beta1_(coefficient(params, "beta1", 0.075)),
      blended_(params.get_or<bool>("blended", true)) {}

void OmegaWallFunction::contribute(const NearWallInputs& in, std::span<const scalar> weights, std::span<scalar> G,
                                   std::span<scalar> omega) const {
    const scalar Cmu25 = std::pow(c_.Cmu, 0.25);
    const auto own = mesh_.owner();
    const auto start = static_cast<std::size_t>(patch().start);
    for (std::size_t i = 0; i < size(); ++i) {
        const auto c = static_cast<std::size_t>(own[start + i]);
        const scalar k = in.k[c], y = in.y[i], w = weights[i], nu = in.nu[i];
        const scalar omega_vis = 6 * nu / (beta1_ * y * y);
        const scalar omega_log = std::sqrt(k) / (Cmu25 * c_.kappa * y);
        bool production = true;
        if (blended_) {
            omega[c] += w * std::sqrt(omega_vis * omega_vis + omega_log * omega_log);
        } else if (Cmu25 * y * std::sqrt(k) / nu > c_.y_plus_lam) {
            omega[c] += w * omega_log;
        } else {
            omega[c] += w * omega_vis;
            production = false;
        }
        if (production) G[c] += w * (in.nut_w[i] + nu) * in.mag_grad_U[i] * Cmu25 * std::sqrt(k) / (c_.kappa * y);
    }
}

namespace {

template <class Bc>
void add(BcRegistry<scalar>& r, const std::string& name, ParamSchema schema) {
    r.add(name,
          [](const PolyMesh& m, label p, const Dict& d, std::span<const scalar> cells) -> std::unique_ptr<BoundaryCondition<scalar>> {
              return std::make_unique<Bc>(m, p, d, cells);
          },
          std::move(schema));
}

ParamSchema wall_function(const char* name, const char* help) {
    return ParamSchema(name, help)
        .optional("value", ParamKind::field, "computed", "initial face values")
        .optional("Cmu", ParamKind::number, "0.09", "model coefficient")
        .optional("kappa", ParamKind::number, "0.41", "von Karman constant")
        .optional("E", ParamKind::number, "9.8", "log-law constant");
}

}  // namespace

void register_turbulence_bcs(BcRegistries& r) {
    auto& s = r.scalar_bcs;
    add<NutkWallFunction>(s, "nutkWallFunction", wall_function("nutkWallFunction", "wall nut from k by the log law (wall-function meshes, y+ 30-300)"));
    add<NutUSpaldingWallFunction>(s, "nutUSpaldingWallFunction",
                                  wall_function("nutUSpaldingWallFunction", "wall nut from U by Spalding's law, valid at any y+"));
    add<NutLowReWallFunction>(s, "nutLowReWallFunction", wall_function("nutLowReWallFunction", "nut = 0 on a wall whose sublayer is resolved (y+ ~ 1)"));
    add<EpsilonWallFunction>(s, "epsilonWallFunction",
                             wall_function("epsilonWallFunction", "epsilon and its production fixed in the wall cells by the log law")
                                 .optional("lowReCorrection", ParamKind::switch_value, "false", "the viscous form below yPlusLam"));
    add<OmegaWallFunction>(s, "omegaWallFunction",
                           wall_function("omegaWallFunction", "omega and its production fixed in the wall cells (viscous and log laws)")
                               .optional("beta1", ParamKind::number, "0.075", "model coefficient")
                               .optional("blended", ParamKind::switch_value, "true", "blend the viscous and log values (else switch at yPlusLam)"));
    // OpenFOAM's kqRWallFunction is a zero gradient that takes (and writes) `value`; the face
    // values follow the cells here from the first evaluation, so it is accepted and not used.
    s.add("kqRWallFunction",
          [](const PolyMesh& m, label p, const Dict& d, std::span<const scalar> cells) -> std::unique_ptr<BoundaryCondition<scalar>> {
              if (const Entry* v = d.find("value")) v->mark_read();
              return std::make_unique<ZeroGradient<scalar>>(m, p, d, cells);
          },
          ParamSchema("kqRWallFunction", "zero gradient of k (and q, R) on a wall")
              .optional("value", ParamKind::field, "cell values", "initial face values (replaced by the cells')"));
    register_turbulence_inlets(r);
}

}  // namespace froude
