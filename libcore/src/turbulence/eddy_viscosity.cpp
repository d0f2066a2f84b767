#include "froude/core/turbulence/eddy_viscosity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/linear/solver_controls.hpp"

namespace froude {

EddyViscosityModel::EddyViscosityModel(const TurbulenceContext& ctx, const Dict& ras, const std::string& type,
                                       const std::vector<std::pair<std::string, scalar>>& coefficients)
    : TurbulenceModel(ctx),
      type_(type),
      ras_(ras),
      nut_(read_field("nut", "[0 2 -1 0 0 0 0]", "0")),
      nu_eff_(calculated_field<scalar>("nuEff", ctx.fv.mesh(), std::vector<scalar>(static_cast<std::size_t>(ctx.fv.mesh().n_cells())))) {
    const Dict& d = coeff_dict();
    for (const auto& [name, fallback] : coefficients) {
        scalar v = fallback;
        if (const Entry* e = d.find(name)) {
            v = e->get<scalar>();
            if (v < 0) e->fail("the " + type + " coefficient " + name + " must not be negative", "a number >= 0");
        }
        coeffs_[name] = v;
        printed_.emplace_back(name, format_scalar(v, 6));
    }
    for (auto [key, member] : {std::pair{"kMin", &k_min_}, {"epsilonMin", &epsilon_min_}, {"omegaMin", &omega_min_}}) {
        if (const Entry* e = ras.find(key)) *member = read_dimensioned_scalar(*e);
    }
}

namespace {

/// An example field file body for the error about a missing one.
std::string example_field(const std::string& name, const std::string& dims, const std::string& value) {
    const std::string wall = name == "nut" ? "nutkWallFunction; value uniform 0;"
                             : name == "k" ? "kqRWallFunction; value uniform " + value + ";"
                                           : name + "WallFunction; value uniform " + value + ";";
    return "write it as OpenFOAM does, e.g.\n"
           "    dimensions      " + dims + ";\n"
           "    internalField   uniform " + value + ";\n"
           "    boundaryField\n    {\n"
           "        inlet  { type fixedValue; value uniform " + value + "; }\n"
           "        walls  { type " + wall + " }\n"
           "        outlet { type zeroGradient; }\n    }";
}

}  // namespace

VolField<scalar> EddyViscosityModel::read_field(const std::string& name, const char* dims, const char* example_value) const {
    const std::string rel = ctx_.time_name + "/" + name;
    if (!ctx_.cs.has_file(rel)) {
        throw_file_error((ctx_.cs.time_root() / rel).string(), "the " + type_ + " turbulence model needs the field " + name + ", and there is no such file",
                         example_field(name, dims, example_value));
    }
    return vol_field_from_file<scalar>(name, ctx_.cs.dict(rel), ctx_.fv.mesh(), ctx_.bcs);
}

const Dict& EddyViscosityModel::coeff_dict() const {
    const Dict* sub = ras_.sub_or_null(type_ + "Coeffs");
    return sub ? *sub : ras_;
}

bool EddyViscosityModel::coeff_switch(const std::string& name, bool fallback) {
    const bool v = coeff_dict().get_or<bool>(name, fallback);
    printed_.emplace_back(name, v ? "true" : "false");
    return v;
}

void EddyViscosityModel::print_coeffs() {
    if (!ras_.get_or<bool>("printCoeffs", false)) return;
    std::string s = type_ + "Coeffs\n{\n";
    for (const auto& [name, value] : printed_) {
        std::string key = "    " + name;
        key.resize(std::max<std::size_t>(key.size() + 1, 20), ' ');
        s += key + value + ";\n";
    }
    ctx_.log.line(s + "}\n");
}

VolField<scalar> EddyViscosityModel::diffusivity(const std::string& name, std::span<const scalar> inv_sigma_cells,
                                                 const std::function<scalar(std::size_t, std::size_t)>& inv_sigma_face) const {
    const auto nut = nut_.cells();
    std::vector<scalar> d(nut.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = nu_cell(i) + inv_sigma_cells[i] * nut[i];
    VolField<scalar> D = calculated_field<scalar>(name, ctx_.fv.mesh(), std::move(d));
    for (std::size_t p = 0; p < D.n_patches(); ++p) {
        const auto nb = nut_.boundary(p).values();
        if (D.boundary(p).size() != nb.size()) continue;
        std::vector<scalar> v = nu_patch(p);
        if (v.size() != nb.size()) continue;  // empty patches hold no values
        for (std::size_t i = 0; i < v.size(); ++i) v[i] += inv_sigma_face(p, i) * nb[i];
        D.boundary(p).restore_values(v);
    }
    return D;
}

void EddyViscosityModel::update_nu_eff() {
    const auto nut = nut_.cells();
    auto cells = nu_eff_.cells();
    for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = nu_cell(i) + nut[i];
    for (std::size_t p = 0; p < nu_eff_.n_patches(); ++p) {
        const auto nb = nut_.boundary(p).values();
        if (nu_eff_.boundary(p).size() != nb.size()) continue;
        std::vector<scalar> v = nu_patch(p);
        if (v.size() != nb.size()) continue;  // empty patches hold no values
        for (std::size_t i = 0; i < v.size(); ++i) v[i] += nb[i];
        nu_eff_.boundary(p).restore_values(v);
    }
}

const VolField<scalar>* EddyViscosityModel::nut() const { return &nut_; }

FvMatrix<Vec3> EddyViscosityModel::div_dev_sigma(VolField<Vec3>& U) const {
    auto m = -fvm::laplacian(ctx_.fv, nu_eff_, U, "laplacian(nuEff,U)");
    auto d = fvc::div_dev2_transpose(ctx_.fv, nu_eff_, U, "grad(U)", "div((nuEff*dev2(T(grad(U)))))");
    for (auto& v : d) v = -v;
    m.add_source(d);
    return m;
}

NearWallInputs EddyViscosityModel::near_wall(std::size_t p, std::span<const scalar> k, NearWallStore& store) const {
    auto& mag_grad_U = store.mag_grad_U;
    auto& mag_U_p = store.mag_U_p;
    store.nu = nu_patch(p);
    const PolyMesh& mesh = ctx_.fv.mesh();
    const Patch& patch = mesh.patches()[p];
    const auto& Ub = ctx_.U.boundary(p);
    const auto sn = Ub.sn_grad(ctx_.U.cells());
    const auto Uw = Ub.values();
    const auto own = mesh.owner();
    mag_grad_U.resize(sn.size());
    mag_U_p.resize(sn.size());
    for (std::size_t i = 0; i < sn.size(); ++i) {
        mag_grad_U[i] = mag(sn[i]);
        mag_U_p[i] = mag(ctx_.U.cells()[static_cast<std::size_t>(own[static_cast<std::size_t>(patch.start) + i])] - Uw[i]);
    }
    NearWallInputs in;
    in.y = patch_y(p);
    in.nu = store.nu;
    in.nut_w = nut_.boundary(p).values();
    in.mag_grad_U = mag_grad_U;
    in.mag_U_p = mag_U_p;
    in.k = k;
    return in;
}

void EddyViscosityModel::finish_nut(const VolField<scalar>& k, const VolField<scalar>& second,
                                    const std::function<scalar(scalar, scalar, std::size_t)>& nut_f) {
    const auto own = ctx_.fv.mesh().owner();
    for (std::size_t p = 0; p < nut_.n_patches(); ++p) {
        if (dynamic_cast<const NutWallFunction*>(&nut_.boundary(p)) || nut_.boundary(p).coupled()) continue;
        const auto kb = k.boundary(p).values(), sb = second.boundary(p).values();
        if (nut_.boundary(p).size() != kb.size() || kb.size() != sb.size()) continue;
        const auto start = static_cast<std::size_t>(nut_.boundary(p).patch().start);
        std::vector<scalar> v(kb.size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = nut_f(kb[i], sb[i], static_cast<std::size_t>(own[start + i]));
        nut_.boundary(p).restore_values(v);
    }
    nut_.correct_boundary(bc_context());
    update_wall_nut(k.cells());
    update_nu_eff();
}

void EddyViscosityModel::update_wall_nut(std::span<const scalar> k) {
    NearWallStore store;
    for (std::size_t p = 0; p < nut_.n_patches(); ++p) {
        if (auto* wf = dynamic_cast<NutWallFunction*>(&nut_.boundary(p))) wf->update(near_wall(p, k, store));
    }
}

std::vector<scalar> EddyViscosityModel::nu_eff_patch(std::size_t p) const {
    const auto v = nu_eff_.boundary(p).values();
    if (v.size() == static_cast<std::size_t>(ctx_.fv.mesh().patches()[p].size)) return {v.begin(), v.end()};
    return TurbulenceModel::nu_eff_patch(p);
}

std::vector<scalar> EddyViscosityModel::y_plus(std::size_t p) const {
    const auto* wf = dynamic_cast<const NutWallFunction*>(&nut_.boundary(p));
    if (!wf) return TurbulenceModel::y_plus(p);
    const VolField<scalar>* k = nullptr;
    for (const auto* f : lookup_) {
        if (f->name() == "k") k = f;
    }
    NearWallStore store;
    return wf->y_plus(near_wall(p, k ? k->cells() : std::span<const scalar>{}, store));
}

std::pair<std::vector<label>, std::vector<scalar>> EddyViscosityModel::apply_cell_wall_functions(VolField<scalar>& field, std::span<const scalar> k,
                                                                                                 std::span<scalar> G) const {
    const PolyMesh& mesh = ctx_.fv.mesh();
    const auto own = mesh.owner();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<int> count(n, 0);
    std::vector<std::size_t> patches;
    for (std::size_t p = 0; p < field.n_patches(); ++p) {
        if (!dynamic_cast<const CellValueWallFunction*>(&field.boundary(p))) continue;
        patches.push_back(p);
        const Patch& patch = mesh.patches()[p];
        for (label f = patch.start; f < patch.start + patch.size; ++f) ++count[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])];
    }
    std::pair<std::vector<label>, std::vector<scalar>> fixed;
    if (patches.empty()) return fixed;
    std::vector<scalar> G0(n, 0.0), v0(n, 0.0), weights;
    NearWallStore store;
    for (const std::size_t p : patches) {
        const Patch& patch = mesh.patches()[p];
        weights.resize(static_cast<std::size_t>(patch.size));
        for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = 1.0 / count[static_cast<std::size_t>(own[static_cast<std::size_t>(patch.start) + i])];
        static_cast<const CellValueWallFunction&>(field.boundary(p)).contribute(near_wall(p, k, store), weights, G0, v0);
    }
    auto cells = field.cells();
    for (std::size_t c = 0; c < n; ++c) {
        if (count[c] == 0) continue;
        G[c] = G0[c];
        cells[c] = v0[c];
        fixed.first.push_back(static_cast<label>(c));
        fixed.second.push_back(v0[c]);
    }
    for (const std::size_t p : patches) static_cast<CellValueWallFunction&>(field.boundary(p)).set_face_values(cells);
    return fixed;
}

void EddyViscosityModel::bound(VolField<scalar>& field, scalar min_value) const {
    const PolyMesh& mesh = ctx_.fv.mesh();
    const Communicator& comm = ctx_.fv.comm();
    auto cells = field.cells();
    scalar lo = std::numeric_limits<scalar>::max(), hi = std::numeric_limits<scalar>::lowest(), sum = 0;
    for (const scalar v : cells) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
    }
    for (std::size_t p = 0; p < field.n_patches(); ++p) {
        for (const scalar v : field.boundary(p).values()) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    lo = comm.min(lo);
    if (!(lo < min_value)) return;
    hi = comm.max(hi);
    const scalar average = comm.sum(sum) / comm.sum(static_cast<scalar>(cells.size()));
    const int digits = ctx_.log.precision();
    ctx_.log.line("bounding " + field.name() + ", min: " + format_scalar(lo, digits) + " max: " + format_scalar(hi, digits) +
                  " average: " + format_scalar(average, digits));
    // Face-area average of max(field, min) over each cell's faces (OpenFOAM's fvc::average).
    const auto n = cells.size();
    std::vector<scalar> num(n, 0.0), den(n, 0.0);
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto w = mesh.weights();
    const auto magSf = mesh.face_mag_areas();
    for (std::size_t f = 0; f < nei.size(); ++f) {
        const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
        const scalar vf = w[f] * std::max(cells[P], min_value) + (1 - w[f]) * std::max(cells[N], min_value);
        num[P] += magSf[f] * vf;
        den[P] += magSf[f];
        num[N] += magSf[f] * vf;
        den[N] += magSf[f];
    }
    for (std::size_t p = 0; p < field.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        const auto vb = field.boundary(p).values();
        if (FvContext::is_empty(patch) || vb.size() != static_cast<std::size_t>(patch.size)) continue;
        for (std::size_t i = 0; i < vb.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            num[static_cast<std::size_t>(own[f])] += magSf[f] * std::max(vb[i], min_value);
            den[static_cast<std::size_t>(own[f])] += magSf[f];
        }
    }
    for (std::size_t c = 0; c < n; ++c) {
        const scalar avg = den[c] > 0 ? num[c] / den[c] : min_value;
        cells[c] = std::max(std::max(cells[c], cells[c] <= 0 ? avg : 0.0), min_value);
    }
    for (std::size_t p = 0; p < field.n_patches(); ++p) {
        std::vector<scalar> v(field.boundary(p).values().begin(), field.boundary(p).values().end());
        bool changed = false;
        for (auto& x : v) {
            if (x < min_value) {
                x = min_value;
                changed = true;
            }
        }
        if (changed) field.boundary(p).restore_values(v);
    }
}

BcContext EddyViscosityModel::bc_context() const {
    BcContext c;
    c.time = ctx_.fv.time().value();
    c.delta_t = ctx_.fv.time().delta_t();
    c.flux = ctx_.phi.faces();
    c.U = &ctx_.U;
    c.comm = &ctx_.fv.comm();
    c.scalar_field = [this](const std::string& name) -> const VolField<scalar>* {
        for (const auto* f : lookup_) {
            if (f->name() == name) return f;
        }
        return nullptr;
    };
    return c;
}

void EddyViscosityModel::solve(FvMatrix<scalar>& eqn, const std::pair<std::vector<label>, std::vector<scalar>>& fixed,
                               const SolveRecorder& record) const {
    const std::string& name = eqn.psi().name();
    if (const auto alpha = ctx_.relaxation ? ctx_.relaxation(name, final_) : std::nullopt) eqn.relax(*alpha);
    if (!fixed.first.empty()) eqn.set_values(fixed.first, fixed.second);
    const auto controls = SolverControls::from_dict(ctx_.cs.dict("system/fvSolution").sub("solvers"), name, final_);
    record(eqn.solve(controls, bc_context()), name);
}

void EddyViscosityModel::declare_transport(std::initializer_list<VolField<scalar>*> fields, bool gradients) const {
    for (VolField<scalar>* f : fields) {
        const std::string n = f->name();
        fvm::ddt(ctx_.fv, *f, "ddt(" + n + ")");
        fvm::div(ctx_.fv, ctx_.phi, *f, "div(phi," + n + ")");
        fvm::laplacian(ctx_.fv, nu_eff_, *f, "laplacian(D" + n + "Eff," + n + ")");
        if (gradients) fvc::grad(ctx_.fv, *f, "grad(" + n + ")");
        SolverControls::from_dict(ctx_.cs.dict("system/fvSolution").sub("solvers"), n, false);
    }
}

void EddyViscosityModel::store_old_times(std::initializer_list<VolField<scalar>*> fields) const {
    for (VolField<scalar>* f : fields) f->store_old_time(std::max(1, ctx_.fv.ddt_scheme("ddt(" + f->name() + ")").n_old_times()));
}

}  // namespace froude
