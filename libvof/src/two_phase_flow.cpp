#include "froude/vof/two_phase_flow.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/algorithms/face_velocity.hpp"
#include "froude/core/field/calculated_field.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/linear/cell_coupling.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/restart_data.hpp"
#include "froude/core/output/xdmf_writer.hpp"

namespace froude {

namespace {

/// The phase fraction field of phase 1, with an error naming the file the phases entry implies.
VolField<scalar> read_alpha(Case& cs, const TwoPhaseMixture& mixture, const std::string& time_name, const PolyMesh& mesh,
                            const BcRegistries& bcs) {
    const std::string name = mixture.alpha1_name();
    const std::string rel = time_name + "/" + name;
    if (!cs.has_file(rel)) {
        cs.dict("constant/transportProperties")
            .at("phases")
            .fail("phase '" + mixture.phase1().name + "' has no phase-fraction field: " + (cs.time_root() / rel).string() + " is missing",
                  "the file " + rel + " (copy " + name + ".orig and run setFields)");
    }
    return vol_field_from_file<scalar>(name, cs.dict(rel), mesh, bcs);
}

/// `value` of a uniformDimensioned field file (constant/g, constant/hRef); its dimensions are read (checked for syntax).
template <class T>
T uniform_value(const Dict& d) {
    if (const Entry* dims = d.find("dimensions")) {
        TokenCursor c(dims->tokens(), *dims);
        c.read_dimensions();
    }
    const Entry& e = d.at("value");
    TokenCursor c(e.tokens(), e);
    const T v = c.read_value<T>();
    c.expect_end();
    return v;
}

/// Values of `vf` everywhere a boundary condition does not already give them: calculated fields'
/// boundary values from a function of the face index.
template <class F>
void set_boundary(VolField<scalar>& vf, F&& value_at_face) {
    const PolyMesh& mesh = vf.mesh();
    for (std::size_t p = 0; p < vf.n_patches(); ++p) {
        if (vf.boundary(p).coupled() || vf.boundary(p).size() == 0) continue;
        const Patch& patch = mesh.patches()[p];
        std::vector<scalar> v(vf.boundary(p).size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = value_at_face(p, i, static_cast<std::size_t>(patch.start) + i);
        vf.boundary(p).restore_values(v);
    }
}

}  // namespace

TwoPhaseFlow::TwoPhaseFlow(Case& cs, const FvContext& fv, const PimpleControl& control, const BcRegistries& bcs,
                           FvSources& sources, const std::string& time_name, Log& log)
    : case_(cs),
      fv_(fv),
      control_(control),
      log_(log),
      sources_(sources),
      mixture_(cs.dict("constant/transportProperties")),
      U_(vol_field_from_file<Vec3>("U", cs.dict(time_name + "/U"), fv.mesh(), bcs)),
      p_rgh_(vol_field_from_file<scalar>("p_rgh", cs.dict(time_name + "/p_rgh"), fv.mesh(), bcs)),
      alpha1_(read_alpha(cs, mixture_, time_name, fv.mesh(), bcs)),
      phi_("phi", fv.mesh(), DimensionSet{{0, 3, -1, 0, 0, 0, 0}}, std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_faces()))),
      rho_phi_("rhoPhi", fv.mesh(), DimensionSet{{1, 0, -1, 0, 0, 0, 0}}, std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_faces()))),
      rho_(calculated_field<scalar>("rho", fv.mesh(), std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_cells())),
                                    DimensionSet{{1, -3, 0, 0, 0, 0, 0}})),
      gh_(calculated_field<scalar>("gh", fv.mesh(), std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_cells())))),
      p_(calculated_field<scalar>("p", fv.mesh(), std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_cells())),
                                  DimensionSet{{1, -1, -2, 0, 0, 0, 0}})),
      nu_(calculated_field<scalar>("nu", fv.mesh(), std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_cells())),
                                   DimensionSet{{0, 2, -1, 0, 0, 0, 0}})),
      alpha_eqn_(fv, cs.dict("system/fvSolution").sub("solvers"), mixture_, log),
      interface_(fv, mixture_.sigma(), alpha_eqn_.controls().c_alpha) {
    const PolyMesh& mesh = fv.mesh();
    sources_.check_fields({"U", alpha1_.name()});
    const bool phi_from_file = cs.has_file(time_name + "/phi");
    if (phi_from_file) {
        phi_ = read_surface_field("phi", cs.dict(time_name + "/phi"), mesh);
    } else {
        log_.line("Reading/calculating face flux field phi");
        auto flux = fvc::flux(fv_, U_, "flux(U)");
        mask_overset_faces(fv_, flux);
        std::copy(flux.begin(), flux.end(), phi_.faces().begin());
    }
    if (fv.moving()) {
        // The flux written is relative to the mesh; computed from U it is absolute.
        Uf_.emplace(fv, U_, phi_.faces(), phi_from_file);
        if (!phi_from_file) make_flux_relative(fv_, phi_.faces());
    }
    overset_flux_.emplace(fv, control, cs.dict("system/fvSolution").sub("solvers"), "p_rgh", log);
    keep_viscosity_alpha();
    auto relaxation = [&control](const std::string& field, bool final) { return control.equation_relaxation(field, final); };
    turbulence_ = make_turbulence_model(TurbulenceContext{cs, fv, relaxation, bcs, U_, phi_, mixture_.nu(1.0), time_name, log, &nu_});
    interface_.correct(alpha1_);
    update_rho();
    // rhoPhi before the first alpha solve: interpolate(rho) phi.
    const auto rho_f = fvc::interpolate(fv_, rho_, "interpolate(rho)");
    for (std::size_t f = 0; f < rho_f.size(); ++f) rho_phi_.faces()[f] = rho_f[f] * phi_.faces()[f];

    // Gravity potential: gh = g . x - ghRef with ghRef = -|g| hRef.
    g_ = uniform_value<Vec3>(cs.dict("constant/g"));
    const scalar h_ref = cs.has_file("constant/hRef") ? uniform_value<scalar>(cs.dict("constant/hRef")) : 0.0;
    gh_ref_ = -mag(g_) * h_ref;
    update_gravity_potential();
    update_face_forces();

    p_fixed_level_ = fv.comm().any(p_rgh_.has_fixed_level());
    std::vector<label> global_cells;
    if (fv.comm().parallel()) global_cells = read_label_list_file(cs.time_root() / "constant" / "polyMesh" / "cellProcAddressing");
    std::tie(p_ref_cell_, p_ref_value_) = control_.pressure_reference(!p_fixed_level_, fv.comm(), global_cells);
    p_rgh_.correct_boundary(bc_context());
    update_p();
    declare_inputs();
}

void TwoPhaseFlow::update_gravity_potential() {
    const PolyMesh& mesh = fv_.mesh();
    const auto C = mesh.cell_centres();
    for (std::size_t i = 0; i < C.size(); ++i) gh_.cells()[i] = dot(g_, C[i]) - gh_ref_;
    const auto Cf = mesh.face_centres();
    ghf_.resize(Cf.size());
    for (std::size_t f = 0; f < Cf.size(); ++f) ghf_[f] = dot(g_, Cf[f]) - gh_ref_;
    set_boundary(gh_, [&](std::size_t, std::size_t, std::size_t f) { return ghf_[f]; });
}

void TwoPhaseFlow::mesh_moved(const CellCoupling* previous) {
    for (VolField<scalar>* f : {&p_rgh_, &alpha1_, &rho_, &gh_, &p_, &nu_}) f->geometry_changed();
    U_.geometry_changed();
    update_gravity_potential();
    turbulence_->mesh_moved();
    const CellCoupling* c = fv_.cell_coupling();
    if (c) {
        // Cells a grid uncovered: their values and old levels from the donors' (rho's current values follow alpha).
        fill_uncovered_levels(*c, U_);
        fill_uncovered_levels(*c, p_rgh_);
        fill_uncovered_levels(*c, alpha1_);
        fill_uncovered_levels(*c, rho_);
    }
    const BcContext ctx = bc_context();
    U_.correct_boundary(ctx);
    alpha1_.correct_boundary(ctx);
    p_rgh_.correct_boundary(ctx);
    // The interface normals turn with the faces; the density and face forces follow.
    keep_viscosity_alpha();
    interface_.correct(alpha1_);
    update_rho();
    update_face_forces();
    update_p();
    if (!c) return;
    // Faces that carry flux again (a bounding cell became calculated) start from the face velocity.
    const auto Ui = Uf_ ? std::vector<Vec3>{} : fvc::interpolate(fv_, U_, "interpolate(U)");
    restart_reactivated_faces(fv_, previous, Uf_ ? Uf_->field().faces() : std::span<const Vec3>(Ui), phi_.faces());
}

void TwoPhaseFlow::declare_inputs() {
    // The scheme and solver entries the loop uses, checked before the first step.
    for (const char* key : {"ddt(rho,U)", "ddt(U)"}) {
        const DdtScheme& s = fv_.ddt_scheme(key);
        if (s.is_steady() || dynamic_cast<const CrankNicolson*>(&s)) {
            fv_.schemes().lookup(SchemeSection::ddt, key).fail("the two-phase solver's momentum advances with Euler or backward", "Euler or backward");
        }
    }
    const auto mu = calculated_field<scalar>("(rho*nuEff)", fv_.mesh(), std::vector<scalar>(alpha1_.cells().size(), 1.0));
    fvm::div(fv_, rho_phi_, U_, "div(rhoPhi,U)");
    fvm::laplacian(fv_, mu, U_, "laplacian((rho*nuEff),U)");
    fvc::div_dev2_transpose(fv_, mu, U_, "grad(U)", "div(((rho*nuEff)*dev2(T(grad(U)))))");
    fvm::laplacian(fv_, std::vector<scalar>(phi_.faces().size(), 1.0), p_rgh_, "laplacian(rAUf,p_rgh)");
    fv_.interpolation_scheme<Vec3>("flux(HbyA)");
    fv_.interpolation_scheme<scalar>("interpolate(rAU)");
    fv_.interpolation_scheme<scalar>("interpolate((rho*rAU))");
    fvc::sn_grad(fv_, rho_, "snGrad(rho)");
    // U's solver even without momentumPredictor (interFoam cases carry it); pcorr's is for the
    // flux correction of moving meshes (read, unused on a static mesh).
    controls("U", false);
    if (control_.momentum_predictor()) {
        controls("U", true);
        fvc::sn_grad(fv_, p_rgh_, "snGrad(p_rgh)");
    }
    if (case_.dict("system/fvSolution").sub("solvers").find("pcorr")) controls("pcorr", false);
    overset_flux_->declare_inputs(true);
    if (control_.n_outer() > 1 || control_.n_correctors() > 1 || control_.n_non_orth() > 0) controls("p_rgh", false);
    controls("p_rgh", true);
    for (const bool final : {false, true}) {
        control_.equation_relaxation("U", final);
        if (const auto f = control_.field_relaxation("p_rgh", final); f && *f != 1) {
            control_.dict().fail("relaxing p_rgh is not available yet", "no p_rgh factor in relaxationFactors { fields }");
        }
    }
}

SolverControls TwoPhaseFlow::controls(const std::string& field, bool final) const {
    return SolverControls::from_dict(case_.dict("system/fvSolution").sub("solvers"), field, final);
}

BcContext TwoPhaseFlow::bc_context() const {
    BcContext ctx;
    ctx.time = fv_.time().value();
    ctx.delta_t = fv_.time().delta_t();
    ctx.flux = phi_.faces();
    ctx.U = &U_;
    ctx.rho = &rho_;
    ctx.comm = &fv_.comm();
    ctx.mesh_flux = fv_.mesh_flux();
    ctx.mesh_velocity = fv_.mesh_velocity();
    ctx.ghf = ghf_;
    ctx.scalar_field = [this](const std::string& name) -> const VolField<scalar>* {
        for (const VolField<scalar>* f : {&alpha1_, &rho_, &p_rgh_, &p_}) {
            if (f->name() == name) return f;
        }
        return nullptr;
    };
    ctx.case_dict = [this](const std::string& path) -> const Dict& { return case_.dict(path); };
    ctx.g = &g_;
    return ctx;
}

void TwoPhaseFlow::update_rho() {
    auto r = rho_.cells();
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = mixture_.rho(alpha1_.cells()[i]);
    for (std::size_t p = 0; p < rho_.n_patches(); ++p) {
        if (rho_.boundary(p).coupled()) rho_.boundary(p).evaluate(rho_.cells(), {});
    }
    set_boundary(rho_, [&](std::size_t p, std::size_t i, std::size_t) { return mixture_.rho(alpha1_.boundary(p).values()[i]); });
}

void TwoPhaseFlow::update_p(bool hold_reference) {
    // p = p_rgh + rho gh, cells and faces; with a free level, p takes pRefValue in the reference
    // cell and p_rgh follows.
    auto set_p = [&] {
        for (std::size_t i = 0; i < p_.cells().size(); ++i) p_.cells()[i] = p_rgh_.cells()[i] + rho_.cells()[i] * gh_.cells()[i];
        set_boundary(p_, [&](std::size_t p, std::size_t i, std::size_t f) {
            return p_rgh_.boundary(p).values()[i] + rho_.boundary(p).values()[i] * ghf_[f];
        });
        for (std::size_t p = 0; p < p_.n_patches(); ++p) {
            if (p_.boundary(p).coupled()) p_.boundary(p).evaluate(p_.cells(), {});
        }
    };
    set_p();
    if (p_fixed_level_ || !hold_reference) return;
    const scalar in_ref = fv_.comm().sum(p_ref_cell_ >= 0 ? p_.cells()[static_cast<std::size_t>(p_ref_cell_)] : 0.0);
    for (auto& v : p_.cells()) v += p_ref_value_ - in_ref;
    for (std::size_t i = 0; i < p_rgh_.cells().size(); ++i) p_rgh_.cells()[i] = p_.cells()[i] - rho_.cells()[i] * gh_.cells()[i];
    p_rgh_.correct_boundary(bc_context());
    set_p();
}

int TwoPhaseFlow::momentum_time_levels() const {
    return std::max({1, fv_.ddt_scheme("ddt(rho,U)").n_old_times(), fv_.ddt_scheme("ddt(U)").n_old_times()});
}

void TwoPhaseFlow::start_step() {
    const int levels = momentum_time_levels();   // backward: U, rho and phi two steps back
    U_.store_old_time(levels);
    phi_.store_old_time(levels);
    alpha1_.store_old_time(1);
    rho_.store_old_time(levels);
    if (Uf_) Uf_->field().store_old_time(levels);
    turbulence_->start_step();
}

void TwoPhaseFlow::correct_turbulence(bool final_outer) {
    if (!turbulence_->enabled() || !control_.turbulence_correction(final_outer)) return;
    turbulence_->correct(
        [this](const std::vector<SolveReport>& reports, const std::string&) {
            for (const auto& r : reports) log_.solve(r);
        },
        final_outer);
}

void TwoPhaseFlow::solve_alpha(Time& time, bool final_outer) {
    FROUDE_REQUIRE(&time == &fv_.time(), "solve_alpha takes the clock of the solver's FvContext");
    alpha1_.correct_boundary(bc_context());
    const int n_sub = alpha_eqn_.controls().n_alpha_subcycles;
    if (n_sub == 1) {
        alpha_eqn_.solve(alpha1_, phi_.faces(), phi_.old_time(1), interface_, final_outer, bc_context());
        const auto rp = alpha_eqn_.rho_phi();
        std::copy(rp.begin(), rp.end(), rho_phi_.faces().begin());
    } else {
        // interFoam's alphaEqnSubCycle: n equal sub-steps, each from the last one's alpha; the
        // momentum equation takes the sub-steps' mean mass flux; alpha's old level is the step's
        // start again afterwards (for the next outer iteration).
        auto step_start = alpha1_.old_level(1);
        std::vector<scalar> rho_phi_sum(rho_phi_.faces().size(), 0.0);
        time.begin_sub_cycle(n_sub);
        while (time.next_sub_step()) {
            if (time.sub_step() > 1) alpha1_.store_old_time(1);
            alpha_eqn_.solve(alpha1_, phi_.faces(), phi_.old_time(1), interface_, final_outer, bc_context());
            const auto rp = alpha_eqn_.rho_phi();
            for (std::size_t f = 0; f < rp.size(); ++f) rho_phi_sum[f] += rp[f] / n_sub;
        }
        time.end_sub_cycle();
        alpha1_.set_old_level(1, std::move(step_start));
        std::copy(rho_phi_sum.begin(), rho_phi_sum.end(), rho_phi_.faces().begin());
    }
    if (!sources_.empty()) {
        sources_.correct(alpha1_);   // relaxation zones blend alpha towards their target
        alpha1_.correct_boundary(bc_context());
    }
    // interFoam's mixture.correct() after the phase fraction: the viscosity from alpha as it is,
    // then the interface once more (which moves the face values of contact-angle walls only: the
    // viscosity keeps the values from before, as interFoam's calcNu does).
    keep_viscosity_alpha();
    interface_.correct(alpha1_);
    update_rho();
    update_face_forces();
}

void TwoPhaseFlow::keep_viscosity_alpha() {
    viscosity_alpha_b_.resize(alpha1_.n_patches());
    for (std::size_t p = 0; p < alpha1_.n_patches(); ++p) {
        const auto b = alpha1_.boundary(p).values();
        viscosity_alpha_b_[p].assign(b.begin(), b.end());
    }
    update_viscosity();
}

void TwoPhaseFlow::update_viscosity() {
    for (std::size_t i = 0; i < nu_.cells().size(); ++i) nu_.cells()[i] = mixture_.nu(alpha1_.cells()[i]);
    set_boundary(nu_, [&](std::size_t p, std::size_t i, std::size_t) { return mixture_.nu(viscosity_alpha_b_[p][i]); });
}

void TwoPhaseFlow::update_face_forces() {
    // f_sigma - ghf snGrad(rho): fixed by alpha and rho, so the same in every corrector of an outer iteration.
    face_forces_ = interface_.surface_tension_force(alpha1_);
    const auto sn_rho = fvc::sn_grad(fv_, rho_, "snGrad(rho)");
    for (std::size_t f = 0; f < face_forces_.size(); ++f) face_forces_[f] -= ghf_[f] * sn_rho[f];
}

void TwoPhaseFlow::predict_momentum(bool final_outer) {
    U_.correct_boundary(bc_context());
    const PolyMesh& mesh = fv_.mesh();
    // rho nuEff = mu + rho nut (interFoam's divDevRhoReff).
    const VolField<scalar>* nut = turbulence_->nut();
    std::vector<scalar> mu_cells(alpha1_.cells().size());
    for (std::size_t i = 0; i < mu_cells.size(); ++i) {
        mu_cells[i] = mixture_.rho_nu(alpha1_.cells()[i]) + (nut ? rho_.cells()[i] * nut->cells()[i] : 0.0);
    }
    auto mu = calculated_field<scalar>("(rho*nuEff)", mesh, std::move(mu_cells));
    set_boundary(mu, [&](std::size_t p, std::size_t i, std::size_t) {
        const scalar turbulent = nut && nut->boundary(p).size() == rho_.boundary(p).size() ? rho_.boundary(p).values()[i] * nut->boundary(p).values()[i] : 0.0;
        return mixture_.rho_nu(viscosity_alpha_b_[p][i]) + turbulent;
    });
    UEqn_.clear();
    UEqn_.push_back(fvm::ddt(fv_, rho_, U_, "ddt(rho,U)") + fvm::div(fv_, rho_phi_, U_, "div(rhoPhi,U)") -
                    fvm::laplacian(fv_, mu, U_, "laplacian((rho*nuEff),U)"));
    FvMatrix<Vec3>& UEqn = UEqn_.front();
    auto d = fvc::div_dev2_transpose(fv_, mu, U_, "grad(U)", "div(((rho*nuEff)*dev2(T(grad(U)))))");
    for (auto& v : d) v = -v;
    UEqn.add_source(d);
    sources_.add(UEqn, &rho_);
    if (const auto a = control_.equation_relaxation("U", final_outer)) UEqn.relax(*a);
    if (control_.momentum_predictor()) {
        // solve(UEqn == reconstruct((f_sigma - ghf snGrad(rho) - snGrad(p_rgh)) |S_f|))
        const auto sn_p = fvc::sn_grad(fv_, p_rgh_, "snGrad(p_rgh)");
        const auto magSf = mesh.face_mag_areas();
        std::vector<scalar> force(face_forces_.size());
        for (std::size_t f = 0; f < force.size(); ++f) force[f] = (face_forces_[f] - sn_p[f]) * magSf[f];
        auto rhs = fvc::reconstruct(fv_, force);
        for (auto& v : rhs) v = -v;
        const std::vector<Vec3> saved = UEqn.source();
        UEqn.add_source(rhs);
        for (const auto& r : UEqn.solve(controls("U", final_outer), bc_context())) log_.solve(r);
        UEqn.source() = saved;
    }
}

void TwoPhaseFlow::correct_pressure(bool final_corrector) {
    p_rgh_.correct_boundary(bc_context());
    const PolyMesh& mesh = fv_.mesh();
    const FvMatrix<Vec3>& UEqn = UEqn_.front();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    const auto n_faces = static_cast<std::size_t>(mesh.n_faces());
    std::vector<scalar> rAU_cells = UEqn.A();
    for (auto& a : rAU_cells) a = 1.0 / a;
    if (fv_.cell_coupling()) {
        // Receptors: rho/A (about dt in either phase) from the donors, over the receptor's own density;
        // 1/A itself jumps by the density ratio across the interface and would mix the phases' values.
        for (std::size_t i = 0; i < n; ++i) rAU_cells[i] *= rho_.cells()[i];
        interpolate_overset<scalar>(fv_, rAU_cells);
        for (std::size_t i = 0; i < n; ++i) rAU_cells[i] /= rho_.cells()[i];
    }
    const auto rAU = calculated_field<scalar>("rAU", mesh, rAU_cells);
    const auto rAUf = fvc::interpolate(fv_, rAU, "interpolate(rAU)");

    std::vector<Vec3> HbyA_cells = UEqn.H();
    for (std::size_t i = 0; i < n; ++i) HbyA_cells[i] *= rAU_cells[i];
    interpolate_overset<Vec3>(fv_, HbyA_cells);
    VolField<Vec3> HbyA = calculated_field<Vec3>("HbyA", mesh, std::move(HbyA_cells));
    constrain_hbya(HbyA, U_);

    std::vector<scalar> phiHbyA = fvc::flux(fv_, HbyA, "flux(HbyA)");
    std::vector<scalar> rho_rAU(n);
    for (std::size_t i = 0; i < n; ++i) rho_rAU[i] = rho_.cells()[i] * rAU_cells[i];
    auto rho_rAU_field = calculated_field<scalar>("(rho*rAU)", mesh, std::move(rho_rAU));
    set_boundary(rho_rAU_field, [&](std::size_t p, std::size_t i, std::size_t) { return rho_.boundary(p).values()[i] * rAU.boundary(p).values()[i]; });
    const auto rho_rAUf = fvc::interpolate(fv_, rho_rAU_field, "interpolate((rho*rAU))");
    const auto ddtCorr = Uf_ ? fvc::ddt_corr(fv_, U_, Uf_->field(), "ddt(U)") : fvc::ddt_corr(fv_, U_, phi_, "ddt(U)");
    for (std::size_t f = 0; f < n_faces; ++f) phiHbyA[f] += rho_rAUf[f] * ddtCorr[f];
    mask_overset_faces(fv_, phiHbyA);
    if (!p_fixed_level_) {
        // The boundary fluxes balance relative to the moving walls (OpenFOAM: makeRelative, adjustPhi, makeAbsolute).
        make_flux_relative(fv_, phiHbyA);
        adjust_phi(phiHbyA, U_, fv_.comm());
        make_flux_relative(fv_, phiHbyA, -1.0);
    }

    // Gravity and surface tension as face fluxes.
    const auto magSf = mesh.face_mag_areas();
    std::vector<scalar> phig(n_faces);
    for (std::size_t f = 0; f < n_faces; ++f) phig[f] = face_forces_[f] * rAUf[f] * magSf[f];
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) std::fill(phig.begin() + p.start, phig.begin() + p.start + p.size, 0.0);
    }
    mask_overset_faces(fv_, phig);
    for (std::size_t f = 0; f < n_faces; ++f) phiHbyA[f] += phig[f];
    constrain_pressure(p_rgh_, U_, phiHbyA, rAUf);

    const auto div_phiHbyA = fvc::div(fv_, phiHbyA);
    for (int corr = 0; corr <= control_.n_non_orth(); ++corr) {
        const bool last = corr == control_.n_non_orth();
        auto pEqn = fvm::laplacian(fv_, rAUf, p_rgh_, "laplacian(rAUf,p_rgh)") == div_phiHbyA;
        // The reference cell keeps its current value (OpenFOAM's getRefCellValue).
        if (p_ref_cell_ >= 0) pEqn.set_reference(p_ref_cell_, p_rgh_.cells()[static_cast<std::size_t>(p_ref_cell_)]);
        else pEqn.set_reference(-1, 0);
        for (const auto& r : pEqn.solve(controls("p_rgh", final_corrector && last), bc_context())) log_.solve(r);
        if (last) {
            auto pf = pEqn.flux();
            for (std::size_t f = 0; f < n_faces; ++f) phi_.faces()[f] = phiHbyA[f] - pf[f];
            mask_overset_faces(fv_, phi_.faces());
            if (overset_flux_->mass_correction()) {
                // The fringe's mass correction moves the velocity too: its flux change is a pressure flux.
                const std::vector<scalar> before(phi_.faces().begin(), phi_.faces().end());
                overset_flux_->correct(phi_.faces(), rAUf, p_rgh_, p_ref_cell_, final_corrector);
                for (std::size_t f = 0; f < n_faces; ++f) pf[f] -= phi_.faces()[f] - before[f];
            }
            std::vector<scalar> accel(n_faces, 0.0);
            for (std::size_t f = 0; f < n_faces; ++f) {
                if (rAUf[f] != 0) accel[f] = (phig[f] - pf[f]) / rAUf[f];
            }
            for (const Patch& p : mesh.patches()) {
                if (FvContext::is_empty(p)) std::fill(accel.begin() + p.start, accel.begin() + p.start + p.size, 0.0);
            }
            const auto rec = fvc::reconstruct(fv_, accel);
            auto U = U_.cells();
            const CellCoupling* coupling = fv_.cell_coupling();
            for (std::size_t i = 0; i < n; ++i) {
                if (!coupling || coupling->types[i] != CellType::hole) U[i] = HbyA.cells()[i] + rAU_cells[i] * rec[i];
            }
            interpolate_overset<Vec3>(fv_, U);
            U_.correct_boundary(bc_context());
            sources_.correct(U_);
        }
    }

    const ContinuityErrors ce = continuity_errors(fv_, phi_.faces());
    cumulative_cont_err_ += ce.global;
    const int digits = log_.precision();
    log_.line("time step continuity errors : sum local = " + format_scalar(ce.sum_local, digits) + ", global = " +
              format_scalar(ce.global, digits) + ", cumulative = " + format_scalar(cumulative_cont_err_, digits));
    overset_flux_->report_interface_flux(phi_.faces());
    if (Uf_) {
        Uf_->correct(U_, phi_.faces());
        make_flux_relative(fv_, phi_.faces());
    }
    update_p();
}

CourantNumber TwoPhaseFlow::interface_courant() const {
    return courant_number(fv_, phi_.faces(), InterfaceProperties::near_interface(alpha1_));
}

scalar TwoPhaseFlow::phase_volume() const {
    const auto V = fv_.mesh().cell_volumes();
    const CellCoupling* c = fv_.cell_coupling();
    scalar v = 0;
    for (std::size_t i = 0; i < V.size(); ++i) {
        if (!c || (c->owned.empty() ? c->calculated(static_cast<label>(i)) : c->owned[i] != 0)) v += alpha1_.cells()[i] * V[i];
    }
    return fv_.comm().sum(v);
}

void TwoPhaseFlow::check_finite() const {
    auto fail = [&](const std::string& field, std::size_t cell) {
        throw NumericalError("the solution diverged: " + field + " is not finite in cell " + std::to_string(cell) + " at time " +
                             fv_.time().name() + " (the last written time is kept; reduce deltaT, maxCo or maxAlphaCo)");
    };
    for (std::size_t i = 0; i < U_.cells().size(); ++i) {
        const Vec3& u = U_.cells()[i];
        if (!std::isfinite(u[0]) || !std::isfinite(u[1]) || !std::isfinite(u[2])) fail("U", i);
        if (!std::isfinite(p_rgh_.cells()[i])) fail("p_rgh", i);
        if (!std::isfinite(alpha1_.cells()[i])) fail(alpha1_.name(), i);
    }
    turbulence_->check_finite();
}

void TwoPhaseFlow::write(const Time& time, int precision, bool binary) const {
    const std::string name = time.name();
    const auto dir = case_.time_root() / name;
    std::filesystem::create_directories(dir);
    write_file_atomic(dir / "U", write_vol_field(U_, name, precision, binary));
    write_file_atomic(dir / "p_rgh", write_vol_field(p_rgh_, name, precision, binary));
    write_file_atomic(dir / "p", write_vol_field(p_, name, precision, binary));
    write_file_atomic(dir / alpha1_.name(), write_vol_field(alpha1_, name, precision, binary));
    write_file_atomic(dir / "phi", write_surface_field(phi_, name, precision, binary));
    for (const VolField<scalar>* f : turbulence_->fields()) write_file_atomic(dir / f->name(), write_vol_field(*f, name, precision, binary));
    for (const VolField<scalar>* f : outputs_) write_file_atomic(dir / f->name(), write_vol_field(*f, name, precision, binary));
    if (fv_.moving()) {
        // The moved points, where OpenFOAM's readers look for them.
        std::filesystem::create_directories(dir / "polyMesh");
        write_points_file(fv_.mesh(), dir / "polyMesh" / "points", MeshWriteOptions{binary, std::max(precision, 10), false});
    }
    TimeData d{time.value(), name, {to_field_data(U_, 17), to_field_data(p_rgh_, 17), to_field_data(p_, 17), to_field_data(alpha1_, 17)}, {}};
    for (const VolField<scalar>* f : turbulence_->fields()) d.fields.push_back(to_field_data(*f, 17));
    for (const VolField<scalar>* f : outputs_) d.fields.push_back(to_field_data(*f, 17));
    add_restart_state(d, time, cumulative_cont_err_, phi_.faces());
    add_bc_states(d, U_);
    add_bc_states(d, p_rgh_);
    add_bc_states(d, alpha1_);
    add_solver_states(d, fv_.solver_states());
    if (Uf_) Uf_->add_state(d);
    // The interface as the last correction left it: recomputing it from the restored alpha
    // would move the contact-angle walls once more.
    d.restart.push_back({"interface:nHatf", flatten(interface_.nHatf())});
    d.restart.push_back({"interface:K", flatten(interface_.K())});
    // The viscosity's alpha on the patches (before the interface moved the contact-angle walls).
    std::vector<scalar> alpha_b;
    for (const auto& b : viscosity_alpha_b_) alpha_b.insert(alpha_b.end(), b.begin(), b.end());
    if (alpha_b.empty()) alpha_b.push_back(0);  // HDF5 keeps no empty datasets
    d.restart.push_back({"viscosity:alpha_b", std::move(alpha_b)});
    // backward's level two steps back after the restart: the start of this step.
    if (momentum_time_levels() > 1 && U_.n_old_times() >= 1) {
        add_old_level(d, U_, phi_);
        d.restart.push_back({"rho_0", flatten(rho_.old_time(1))});
    }
    write_time_h5(fv_.mesh(), case_.time_root(), d);
}

bool TwoPhaseFlow::restore(const std::string& time_name, Time& time) {
    const auto restart = read_restart_state(case_.time_root(), time_name, time, cumulative_cont_err_, phi_.faces());
    if (!restart) return false;
    for (const FieldData& f : restart->fields) {
        if (f.name == "U") assign_values(U_, f);
        if (f.name == "p_rgh") assign_values(p_rgh_, f);
        if (f.name == alpha1_.name()) assign_values(alpha1_, f);
    }
    turbulence_->restore(restart->fields);
    alpha_eqn_.set_continuing(true);
    for (VolField<scalar>* f : {&p_rgh_, &alpha1_}) restore_bc_states(*restart, *f);
    restore_bc_states(*restart, U_);
    fv_.restore_solver_states(solver_states(*restart));
    if (Uf_) Uf_->restore(*restart, (output_dir(case_.time_root()) / (time_name + ".h5")).string());
    // What the constructor derived from the fields, again from the restored ones; the interface
    // as it was (older restart files without it: recomputed).
    const NamedArray* nHatf = restart->find_restart("interface:nHatf");
    const NamedArray* K = restart->find_restart("interface:K");
    if (nHatf && K) {
        interface_.restore(nHatf->values, K->values);
    } else {
        interface_.correct(alpha1_);
    }
    // The viscosity as the last alpha solve left it, from the full-precision fractions (older files: alpha's patches).
    if (const NamedArray* alpha_b = restart->find_restart("viscosity:alpha_b")) {
        std::size_t k = 0;
        for (auto& b : viscosity_alpha_b_) {
            FROUDE_REQUIRE(k + b.size() <= alpha_b->values.size(), "restart data of " + time_name + ": viscosity:alpha_b of another mesh");
            std::copy_n(alpha_b->values.begin() + static_cast<std::ptrdiff_t>(k), b.size(), b.begin());
            k += b.size();
        }
        update_viscosity();
    } else {
        keep_viscosity_alpha();
    }
    if (restore_old_level(*restart, U_, phi_, "restart data of " + time_name)) {
        // rho one step back too (the current rho follows from alpha below).
        const NamedArray* rho0 = restart->find_restart("rho_0");
        FROUDE_REQUIRE(rho0 && rho0->values.size() == rho_.cells().size(), "restart data of " + time_name + ": no old-time rho");
        std::copy(rho0->values.begin(), rho0->values.end(), rho_.cells().begin());
        rho_.store_old_time(1);
    }
    update_rho();
    update_face_forces();
    const auto rho_f = fvc::interpolate(fv_, rho_, "interpolate(rho)");
    for (std::size_t f = 0; f < rho_f.size(); ++f) rho_phi_.faces()[f] = rho_f[f] * phi_.faces()[f];
    update_p(false);  // p_rgh as written: its reference level was held when it was (shifting again moves its last bits)
    return true;
}

}  // namespace froude
