#include "froude/core/algorithms/incompressible_flow.hpp"

#include <cmath>
#include <functional>
#include <optional>

#include "froude/core/algorithms/face_velocity.hpp"
#include "froude/core/algorithms/overset_flux_control.hpp"
#include "froude/core/bc/fixed_flux_pressure.hpp"
#include "froude/core/bc/inlet_outlet.hpp"
#include "froude/core/field/calculated_field.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/restart_data.hpp"
#include "froude/core/output/xdmf_writer.hpp"

namespace froude {

namespace {

/// nu from transportProperties: `nu [0 2 -1 0 0 0 0] 0.01;`, `nu nu [..] 0.01;` or `nu 0.01;`.
scalar read_nu(const Dict& tp) {
    if (const Entry* m = tp.find("transportModel")) {
        if (m->get<std::string>() != "Newtonian") m->fail("transport model '" + m->get<std::string>() + "' is not available", "Newtonian");
    }
    const Entry& e = tp.at("nu");
    const scalar nu = read_dimensioned_scalar(e);
    if (!(nu > 0)) e.fail("the viscosity must be positive", "nu > 0 (m^2/s)");
    return nu;
}

}  // namespace

IncompressibleFlow::IncompressibleFlow(Case& cs, const FvContext& fv, const PimpleControl& control, const BcRegistries& bcs,
                                       FvSources& sources, const std::string& time_name, Log& log)
    : case_(cs),
      fv_(fv),
      control_(control),
      log_(log),
      sources_(sources),
      U_(vol_field_from_file<Vec3>("U", cs.dict(time_name + "/U"), fv.mesh(), bcs)),
      p_(vol_field_from_file<scalar>("p", cs.dict(time_name + "/p"), fv.mesh(), bcs)),
      phi_("phi", fv.mesh(), DimensionSet{{0, 3, -1, 0, 0, 0, 0}}, std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_faces()))) {
    nu_ = read_nu(cs.dict("constant/transportProperties"));
    sources_.check_fields({"U"});
    if (control.mode() == CouplingMode::piso && cs.has_file("constant/turbulenceProperties")) {
        // icoFoam's PISO is laminar; turbulent transient runs use PIMPLE (pimpleFoam).
        const Dict& tp = cs.dict("constant/turbulenceProperties");
        const Entry& sim = tp.at("simulationType");
        if (sim.get<std::string>() != "laminar") sim.fail("a turbulence model with PISO (icoFoam's algorithm)", "laminar, or a PIMPLE dictionary in system/fvSolution for pimpleFoam's algorithm");
        tp.mark_all_read();
    }
    const bool phi_from_file = cs.has_file(time_name + "/phi");
    if (phi_from_file) {
        phi_ = read_surface_field("phi", cs.dict(time_name + "/phi"), fv.mesh());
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
    auto relaxation = [&control](const std::string& field, bool final) { return control.equation_relaxation(field, final); };
    turbulence_ = make_turbulence_model(TurbulenceContext{cs, fv, relaxation, bcs, U_, phi_, nu_, time_name, log});
    p_fixed_level_ = fv.comm().any(p_.has_fixed_level());
    overset_flux_.emplace(fv, control, cs.dict("system/fvSolution").sub("solvers"), "p", log);
    // pRefCell numbers the whole mesh's cells: a processor mesh maps its own through cellProcAddressing.
    std::vector<label> global_cells;
    if (fv.comm().parallel()) global_cells = read_label_list_file(cs.time_root() / "constant" / "polyMesh" / "cellProcAddressing");
    std::tie(p_ref_cell_, p_ref_value_) = control_.pressure_reference(!p_fixed_level_, fv.comm(), global_cells);
    declare_inputs();
}

void IncompressibleFlow::declare_inputs() {
    // Every scheme and solver entry the time loop uses, built once now: mistakes are reported
    // before the first step, and the unused-key check sees every key as read.
    const bool piso = control_.mode() == CouplingMode::piso;
    auto UEqn = fvm::ddt(fv_, U_, "ddt(U)") + fvm::div(fv_, phi_, U_, "div(phi,U)") +
                (piso ? -fvm::laplacian(fv_, nu_, U_, "laplacian(nu,U)") : turbulence_->div_dev_sigma(U_));
    const auto rAU = calculated_field<scalar>("(1|A(U))", fv_.mesh(), UEqn.A());
    auto pEqn = fvm::laplacian(fv_, rAU, p_, "laplacian((1|A(U)),p)");
    fvc::grad(fv_, p_, "grad(p)");
    fv_.interpolation_scheme<Vec3>("flux(HbyA)");
    fv_.interpolation_scheme<scalar>("interpolate((1|A(U)))");
    const bool pimple = control_.mode() == CouplingMode::pimple;
    if (!pimple || control_.n_outer() > 1) controls("U", false);
    if (pimple) controls("U", true);
    if (control_.mode() == CouplingMode::simple || control_.n_outer() > 1 || control_.n_correctors() > 1 || control_.n_non_orth() > 0) {
        controls("p", false);
    }
    if (control_.mode() != CouplingMode::simple) controls("p", true);
    overset_flux_->declare_inputs(control_.mode() != CouplingMode::simple);
    for (const bool final : {false, true}) {
        if (control_.mode() == CouplingMode::piso) break;  // icoFoam reads no relaxation factors
        control_.equation_relaxation("U", final);
        control_.field_relaxation("p", final);
    }
}

void IncompressibleFlow::record(const std::vector<SolveReport>& reports, const std::string& field) {
    // One solve of `field` (a vector's components: its largest initial residual, as OpenFOAM's cmptMax).
    scalar r = 0;
    for (const auto& rep : reports) {
        log_.solve(rep);
        r = std::max(r, rep.initial_residual);
    }
    auto [it, first] = step_residuals_.try_emplace(field, StepResiduals{r, r});
    if (!first) it->second.latest = r;
}

std::map<std::string, scalar> IncompressibleFlow::initial_residuals() const {
    std::map<std::string, scalar> out;
    for (const auto& [name, r] : step_residuals_) out[name] = r.first;
    return out;
}

SolverControls IncompressibleFlow::controls(const std::string& field, bool final) const {
    return SolverControls::from_dict(case_.dict("system/fvSolution").sub("solvers"), field, final);
}

BcContext IncompressibleFlow::bc_context() const {
    BcContext ctx;
    ctx.time = fv_.time().value();
    ctx.delta_t = fv_.time().delta_t();
    ctx.flux = phi_.faces();
    ctx.U = &U_;
    ctx.comm = &fv_.comm();
    ctx.mesh_flux = fv_.mesh_flux();
    ctx.mesh_velocity = fv_.mesh_velocity();
    ctx.scalar_field = [this](const std::string& name) -> const VolField<scalar>* { return name == p_.name() ? &p_ : nullptr; };
    return ctx;
}

void IncompressibleFlow::start_step() {
    step_residuals_.clear();
    const int levels = std::max(1, fv_.ddt_scheme("ddt(U)").n_old_times());
    U_.store_old_time(levels);
    phi_.store_old_time(levels);
    if (Uf_) Uf_->field().store_old_time(levels);
    turbulence_->start_step();
}

void IncompressibleFlow::correct_turbulence(bool final_outer) {
    if (!turbulence_->enabled() || !control_.turbulence_correction(final_outer)) return;
    const bool final = control_.mode() == CouplingMode::pimple && final_outer;
    turbulence_->correct([this](const std::vector<SolveReport>& r, const std::string& field) { record(r, field); }, final);
}

void IncompressibleFlow::predict_momentum(bool final_outer) {
    // Boundary values from the current time, flux and fields before they enter the matrix (OpenFOAM's
    // updateCoeffs at assembly): time-dependent values, inflow/outflow switches on phi.
    U_.correct_boundary(bc_context());
    const bool piso = control_.mode() == CouplingMode::piso;
    UEqn_.clear();
    // pimpleFoam/simpleFoam: the model's stress, - laplacian(nuEff, U) - div(nuEff dev2(T(grad U))).
    UEqn_.push_back(fvm::ddt(fv_, U_, "ddt(U)") + fvm::div(fv_, phi_, U_, "div(phi,U)") +
                    (piso ? -fvm::laplacian(fv_, nu_, U_, "laplacian(nu,U)") : turbulence_->div_dev_sigma(U_)));
    FvMatrix<Vec3>& UEqn = UEqn_.front();
    sources_.add(UEqn);
    const bool final = control_.mode() == CouplingMode::pimple && final_outer;
    final_outer_ = final;
    // For p's relaxation: p at the start of the outer iteration (OpenFOAM's prevIter), cells and patches.
    p_prev_iter_.assign(p_.cells().begin(), p_.cells().end());
    p_prev_iter_boundary_.clear();
    for (std::size_t i = 0; i < p_.n_patches(); ++i) p_prev_iter_boundary_.emplace_back(p_.boundary(i).values().begin(), p_.boundary(i).values().end());
    // icoFoam (PISO) never relaxes; pimpleFoam and simpleFoam do.
    const bool relaxes = control_.mode() != CouplingMode::piso;
    if (const auto alpha = relaxes ? control_.equation_relaxation("U", final) : std::nullopt) UEqn.relax(*alpha);
    sources_.constrain(UEqn);
    if (control_.momentum_predictor()) {
        // solve(UEqn == -grad(p)), keeping UEqn itself free of the pressure gradient for A and H.
        const std::vector<Vec3> saved = UEqn.source();
        UEqn.add_source(fvc::grad(fv_, p_, "grad(p)"));
        record(UEqn.solve(controls("U", final), bc_context()), "U");
        UEqn.source() = saved;
        sources_.correct(U_);  // as pimpleFoam and simpleFoam: after the predictor and after the pressure correction
    }
}

void IncompressibleFlow::correct_pressure(bool final_corrector) {
    // pFinal on the last corrector of every outer iteration (v1912's finalInnerIter); simpleFoam never.
    const bool final = final_corrector && control_.mode() != CouplingMode::simple;
    p_.correct_boundary(bc_context());  // e.g. totalPressure from the current U and phi
    const PolyMesh& mesh = fv_.mesh();
    const FvMatrix<Vec3>& UEqn = UEqn_.front();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<scalar> rAU_cells = UEqn.A();
    for (auto& a : rAU_cells) a = 1.0 / a;
    interpolate_overset<scalar>(fv_, rAU_cells);
    const VolField<scalar> rAU = calculated_field<scalar>("(1|A(U))", mesh, rAU_cells);

    // HbyA = H/A, taking U's values on patches where U is fixed (OpenFOAM's constrainHbyA).
    std::vector<Vec3> HbyA_cells = UEqn.H();
    for (std::size_t i = 0; i < n; ++i) HbyA_cells[i] *= rAU_cells[i];
    interpolate_overset<Vec3>(fv_, HbyA_cells);
    VolField<Vec3> HbyA = calculated_field<Vec3>("HbyA", mesh, std::move(HbyA_cells));
    constrain_hbya(HbyA, U_);

    // Rhie-Chow face flux with the ddt correction.
    std::vector<scalar> phiHbyA = fvc::flux(fv_, HbyA, "flux(HbyA)");
    const auto rAUf = fvc::interpolate(fv_, rAU, "interpolate((1|A(U)))");
    const auto ddtCorr = Uf_ ? fvc::ddt_corr(fv_, U_, Uf_->field(), "ddt(U)") : fvc::ddt_corr(fv_, U_, phi_, "ddt(U)");
    for (std::size_t f = 0; f < phiHbyA.size(); ++f) phiHbyA[f] += rAUf[f] * ddtCorr[f];
    mask_overset_faces(fv_, phiHbyA);
    if (!p_fixed_level_) {
        // The boundary fluxes balance relative to the moving walls (OpenFOAM: makeRelative, adjustPhi, makeAbsolute).
        make_flux_relative(fv_, phiHbyA);
        adjust_phi(phiHbyA, U_, fv_.comm());
        make_flux_relative(fv_, phiHbyA, -1.0);
    }

    // SIMPLEC (consistent yes): rAtU = 1/(1/rAU - H1) replaces rAU in the pressure equation, with
    // the flux and HbyA corrected by the difference (OpenFOAM's pEqn.H). Plain SIMPLE/PIMPLE: rAtU = rAU.
    const bool consistent = control_.consistent() && control_.mode() != CouplingMode::piso;
    std::vector<scalar> rAtU_cells = rAU_cells;
    if (consistent) {
        const std::vector<scalar> H1 = UEqn.H1();
        for (std::size_t i = 0; i < n; ++i) rAtU_cells[i] = 1.0 / (1.0 / rAU_cells[i] - H1[i]);
        interpolate_overset<scalar>(fv_, rAtU_cells);
    }
    std::optional<VolField<scalar>> rAtU_consistent;
    if (consistent) rAtU_consistent.emplace(calculated_field<scalar>("(1|((1|(1|A(U)))-H(1)))", mesh, rAtU_cells));
    const VolField<scalar>& rAtU = consistent ? *rAtU_consistent : rAU;
    const std::string& rAtU_name = rAtU.name();
    std::vector<scalar> rAtUf_consistent;
    std::span<const scalar> rAtUf = rAUf;
    if (consistent) {
        std::vector<scalar> diff(n);
        for (std::size_t i = 0; i < n; ++i) diff[i] = rAtU_cells[i] - rAU_cells[i];
        const auto diff_f = fvc::interpolate(fv_, calculated_field<scalar>("((1|((1|(1|A(U)))-H(1)))-(1|A(U)))", mesh, std::move(diff)),
                                             "interpolate(((1|((1|(1|A(U)))-H(1)))-(1|A(U))))");
        const auto sn_grad_p = fvc::sn_grad(fv_, p_, "snGrad(p)");
        const auto mag_sf = mesh.face_mag_areas();
        for (std::size_t f = 0; f < phiHbyA.size(); ++f) phiHbyA[f] += diff_f[f] * sn_grad_p[f] * mag_sf[f];
        const auto gradp = fvc::grad(fv_, p_, "grad(p)");
        for (std::size_t i = 0; i < n; ++i) HbyA.cells()[i] -= (rAU_cells[i] - rAtU_cells[i]) * gradp[i];
        interpolate_overset<Vec3>(fv_, HbyA.cells());
        mask_overset_faces(fv_, phiHbyA);  // again: the correction reached faces no calculated cell sees
        rAtUf_consistent = fvc::interpolate(fv_, rAtU, "interpolate(" + rAtU_name + ")");
        rAtUf = rAtUf_consistent;
    }
    constrain_pressure(p_, U_, phiHbyA, rAtUf);

    const auto div_phiHbyA = fvc::div(fv_, phiHbyA);
    for (int corr = 0; corr <= control_.n_non_orth(); ++corr) {
        const bool last = corr == control_.n_non_orth();
        auto pEqn = fvm::laplacian(fv_, rAtU, p_, "laplacian(" + rAtU_name + ",p)") == div_phiHbyA;
        pEqn.set_reference(p_ref_cell_, p_ref_value_);
        record(pEqn.solve(controls("p", final && last), bc_context()), "p");
        if (last) {
            const auto pf = pEqn.flux();
            for (std::size_t f = 0; f < pf.size(); ++f) phi_.faces()[f] = phiHbyA[f] - pf[f];
            mask_overset_faces(fv_, phi_.faces());
        }
    }
    overset_flux_->correct(phi_.faces(), rAtUf, p_, p_ref_cell_, final);

    const ContinuityErrors ce = continuity_errors(fv_, phi_.faces());
    const scalar sum_local = ce.sum_local, global = ce.global;
    cumulative_cont_err_ += global;
    const int digits = log_.precision();
    log_.line("time step continuity errors : sum local = " + format_scalar(sum_local, digits) + ", global = " +
              format_scalar(global, digits) + ", cumulative = " + format_scalar(cumulative_cont_err_, digits));
    overset_flux_->report_interface_flux(phi_.faces());

    if (const auto alpha = control_.mode() != CouplingMode::piso ? control_.field_relaxation("p", final_outer_) : std::nullopt) {
        // p = p_prev + alpha (p - p_prev), p_prev from the start of the outer iteration.
        auto p = p_.cells();
        for (std::size_t i = 0; i < n; ++i) p[i] = p_prev_iter_[i] + *alpha * (p[i] - p_prev_iter_[i]);
        // The boundary values relax the same way; they are not re-evaluated (OpenFOAM's operator==),
        // except across processors, where the cells on the other side have relaxed too.
        for (std::size_t b = 0; b < p_.n_patches(); ++b) {
            if (p_.boundary(b).coupled()) {
                p_.boundary(b).evaluate(p_.cells(), bc_context());
                continue;
            }
            std::vector<scalar> v(p_.boundary(b).values().begin(), p_.boundary(b).values().end());
            for (std::size_t i = 0; i < v.size(); ++i) v[i] = p_prev_iter_boundary_[b][i] + *alpha * (v[i] - p_prev_iter_boundary_[b][i]);
            p_.boundary(b).restore_values(v);
        }
    }

    // U = HbyA - rAU grad(p)
    const auto gradp = fvc::grad(fv_, p_, "grad(p)");
    auto U = U_.cells();
    for (std::size_t i = 0; i < n; ++i) U[i] = HbyA.cells()[i] - rAtU_cells[i] * gradp[i];
    interpolate_overset<Vec3>(fv_, U);
    U_.correct_boundary(bc_context());
    sources_.correct(U_);
    if (Uf_) {
        Uf_->correct(U_, phi_.faces());
        make_flux_relative(fv_, phi_.faces());
    }
}

void IncompressibleFlow::mesh_moved(const CellCoupling* previous) {
    U_.geometry_changed();
    p_.geometry_changed();
    turbulence_->mesh_moved();
    const CellCoupling* c = fv_.cell_coupling();
    if (c) {
        fill_uncovered_levels(*c, U_);
        fill_uncovered_levels(*c, p_);
    }
    U_.correct_boundary(bc_context());
    p_.correct_boundary(bc_context());
    if (!c) return;
    // Faces that carry flux again (a bounding cell became calculated) start from the face velocity.
    const auto Ui = Uf_ ? std::vector<Vec3>{} : fvc::interpolate(fv_, U_, "interpolate(U)");
    restart_reactivated_faces(fv_, previous, Uf_ ? Uf_->field().faces() : std::span<const Vec3>(Ui), phi_.faces());
}

CourantNumber IncompressibleFlow::courant() const { return courant_number(fv_, phi_.faces()); }

void IncompressibleFlow::check_finite() const {
    auto fail = [&](const std::string& field, std::size_t cell) {
        throw NumericalError("the solution diverged: " + field + " is not finite in cell " + std::to_string(cell) + " at time " +
                             fv_.time().name() + " (the last written time is kept; reduce deltaT or maxCo)");
    };
    for (std::size_t i = 0; i < U_.cells().size(); ++i) {
        const Vec3& u = U_.cells()[i];
        if (!std::isfinite(u[0]) || !std::isfinite(u[1]) || !std::isfinite(u[2])) fail("U", i);
        if (!std::isfinite(p_.cells()[i])) fail("p", i);
    }
    turbulence_->check_finite();
}

void IncompressibleFlow::write(const Time& time, int precision, bool binary) const {
    const std::string name = time.name();
    const auto dir = case_.time_root() / name;
    std::filesystem::create_directories(dir);
    write_file_atomic(dir / "U", write_vol_field(U_, name, precision, binary));
    write_file_atomic(dir / "p", write_vol_field(p_, name, precision, binary));
    write_file_atomic(dir / "phi", write_surface_field(phi_, name, precision, binary));
    for (const VolField<scalar>* f : turbulence_->fields()) write_file_atomic(dir / f->name(), write_vol_field(*f, name, precision, binary));
    for (const VolField<scalar>* f : outputs_) write_file_atomic(dir / f->name(), write_vol_field(*f, name, precision, binary));
    if (fv_.moving()) {
        // The moved points, where OpenFOAM's readers look for them.
        std::filesystem::create_directories(dir / "polyMesh");
        write_points_file(fv_.mesh(), dir / "polyMesh" / "points", MeshWriteOptions{binary, std::max(precision, 10), false});
    }

    // The same time at full precision for ParaView and for an exact restart.
    TimeData d{time.value(), name, {to_field_data(U_, 17), to_field_data(p_, 17)}, {}};
    for (const VolField<scalar>* f : turbulence_->fields()) d.fields.push_back(to_field_data(*f, 17));
    for (const VolField<scalar>* f : outputs_) d.fields.push_back(to_field_data(*f, 17));
    add_restart_state(d, time, cumulative_cont_err_, phi_.faces());
    add_bc_states(d, U_);
    add_bc_states(d, p_);
    for (NamedArray& a : sources_.state()) d.restart.push_back(std::move(a));
    add_solver_states(d, fv_.solver_states());
    sources_.write_state(dir);
    if (U_.n_old_times() >= 1 && phi_.n_old_times() >= 1) add_old_level(d, U_, phi_);
    if (Uf_) Uf_->add_state(d);  // a moving mesh's face velocity and its level at the step's start
    if (const auto* cn = dynamic_cast<const CrankNicolson*>(&fv_.ddt_scheme("ddt(U)"))) {
        for (auto& [quantity, values] : cn->state()) d.restart.push_back({"ddt0:" + quantity, values});
    }
    for (auto& a : d.restart) {
        if (a.values.empty()) a.values.push_back(0);  // HDF5 keeps no empty datasets; sizes are checked on reading
    }
    write_time_h5(fv_.mesh(), case_.time_root(), d);
}

bool IncompressibleFlow::restore(const std::string& time_name, Time& time) {
    const auto restart = read_restart_state(case_.time_root(), time_name, time, cumulative_cont_err_, phi_.faces());
    if (!restart) return false;
    const TimeData& d = *restart;
    const auto file = output_dir(case_.time_root()) / (time_name + ".h5");
    for (const FieldData& f : d.fields) {
        if (f.name == "U") assign_values(U_, f);
        if (f.name == "p") assign_values(p_, f);
    }
    restore_bc_states(d, U_);
    restore_bc_states(d, p_);
    sources_.restore_state(d);
    fv_.restore_solver_states(solver_states(d));
    turbulence_->restore(d.fields);
    restore_old_level(d, U_, phi_, file.string());
    if (Uf_) Uf_->restore(d, file.string());
    // CrankNicolson's old derivatives (of U and phi), as OpenFOAM reads its ddt0 fields.
    if (const auto* cn = dynamic_cast<const CrankNicolson*>(&fv_.ddt_scheme("ddt(U)"))) {
        for (const NamedArray& a : d.restart) {
            if (a.name.starts_with("ddt0:")) cn->restore(a.name.substr(5), a.values, time);
        }
    }
    return true;
}

}  // namespace froude
