#include "froude/core/algorithms/incompressible_flow.hpp"

#include <cmath>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

/// nu from transportProperties: `nu [0 2 -1 0 0 0 0] 0.01;`, `nu nu [..] 0.01;` or `nu 0.01;`.
scalar read_nu(const Dict& tp) {
    if (const Entry* m = tp.find("transportModel")) {
        if (m->get<std::string>() != "Newtonian") m->fail("transport model '" + m->get<std::string>() + "' is not available", "Newtonian");
    }
    const Entry& e = tp.at("nu");
    TokenCursor c(e.tokens(), e);
    if (!c.at_end() && c.peek().is_word()) c.next();
    if (c.peek().is_punct('[')) c.read_dimensions();
    const scalar nu = c.read_scalar();
    c.expect_end();
    if (!(nu > 0)) e.fail("the viscosity must be positive", "nu > 0 (m^2/s)");
    return nu;
}

bool level_fixed(const VolField<scalar>& p) {
    for (std::size_t i = 0; i < p.n_patches(); ++i) {
        if (!FvContext::is_empty(p.mesh().patches()[i]) && p.boundary(i).fixes_value()) return true;
    }
    return false;
}

/// OpenFOAM's adjustPhi: with the pressure level free, scales the adjustable outflow so that the
/// boundary fluxes balance (closed domains: nothing to do).
void adjust_phi(std::vector<scalar>& phi, const VolField<Vec3>& U) {
    const PolyMesh& mesh = U.mesh();
    scalar mass_in = 0, fixed_out = 0, adjustable_out = 0;
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        const bool fixed = U.boundary(p).fixes_value();
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            const scalar v = phi[static_cast<std::size_t>(f)];
            if (v < 0) mass_in -= v;
            else (fixed ? fixed_out : adjustable_out) += v;
        }
    }
    const scalar total = mass_in + fixed_out + adjustable_out;
    if (total <= 0) return;
    if (adjustable_out > 1e-300 && adjustable_out / total > 1e-15) {
        const scalar factor = (mass_in - fixed_out) / adjustable_out;
        for (std::size_t p = 0; p < U.n_patches(); ++p) {
            const Patch& patch = mesh.patches()[p];
            if (FvContext::is_empty(patch) || U.boundary(p).fixes_value()) continue;
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                if (phi[static_cast<std::size_t>(f)] > 0) phi[static_cast<std::size_t>(f)] *= factor;
            }
        }
    } else if (std::abs(fixed_out - mass_in) / total > 1e-8) {
        throw NumericalError("continuity error cannot be removed by adjusting the outflow: inflow " + format_scalar(mass_in, 6) +
                             ", fixed outflow " + format_scalar(fixed_out, 6) +
                             "; give p a fixed level on an outlet or let U float there (zeroGradient, inletOutlet)");
    }
}

}  // namespace

IncompressibleFlow::IncompressibleFlow(Case& cs, const FvContext& fv, const PimpleControl& control, const BcRegistries& bcs,
                                       const std::string& time_name, Log& log)
    : case_(cs),
      fv_(fv),
      control_(control),
      log_(log),
      U_(vol_field_from_file<Vec3>("U", cs.dict(time_name + "/U"), fv.mesh(), bcs)),
      p_(vol_field_from_file<scalar>("p", cs.dict(time_name + "/p"), fv.mesh(), bcs)),
      phi_("phi", fv.mesh(), DimensionSet{{0, 3, -1, 0, 0, 0, 0}}, std::vector<scalar>(static_cast<std::size_t>(fv.mesh().n_faces()))) {
    nu_ = read_nu(cs.dict("constant/transportProperties"));
    if (cs.has_file(time_name + "/phi")) {
        phi_ = read_surface_field("phi", cs.dict(time_name + "/phi"), fv.mesh());
    } else {
        log_.line("Reading/calculating face flux field phi");
        auto flux = fvc::flux(fv_, U_, "flux(U)");
        std::copy(flux.begin(), flux.end(), phi_.faces().begin());
    }
    std::tie(p_ref_cell_, p_ref_value_) = control_.pressure_reference(!level_fixed(p_));
    declare_inputs();
}

void IncompressibleFlow::declare_inputs() {
    // Every scheme and solver entry the time loop uses, built once now: mistakes are reported
    // before the first step, and the unused-key check sees every key as read.
    const bool piso = control_.mode() == CouplingMode::piso;
    auto UEqn = fvm::ddt(fv_, U_, "ddt(U)") + fvm::div(fv_, phi_, U_, "div(phi,U)") -
                fvm::laplacian(fv_, nu_, U_, piso ? "laplacian(nu,U)" : "laplacian(nuEff,U)");
    const auto rAU = calculated_field<scalar>("(1|A(U))", fv_.mesh(), UEqn.A());
    auto pEqn = fvm::laplacian(fv_, rAU, p_, "laplacian((1|A(U)),p)");
    fvc::grad(fv_, p_, "grad(p)");
    fv_.interpolation_scheme<Vec3>("flux(HbyA)");
    fv_.interpolation_scheme<scalar>("interpolate((1|A(U)))");
    for (const bool final : {false, true}) {
        if (final || control_.mode() != CouplingMode::pimple) controls("U", final && control_.mode() == CouplingMode::pimple);
        controls("p", final);
        control_.equation_relaxation("U", final);
        control_.field_relaxation("p", final);
    }
}

SolverControls IncompressibleFlow::controls(const std::string& field, bool final) const {
    return SolverControls::from_dict(case_.dict("system/fvSolution").sub("solvers"), field, final);
}

void IncompressibleFlow::start_step() {
    const int levels = std::max(1, fv_.ddt_scheme("ddt(U)").n_old_times());
    U_.store_old_time(levels);
    phi_.store_old_time(levels);
}

void IncompressibleFlow::predict_momentum(bool final_outer) {
    const bool piso = control_.mode() == CouplingMode::piso;
    UEqn_.clear();
    UEqn_.push_back(fvm::ddt(fv_, U_, "ddt(U)") + fvm::div(fv_, phi_, U_, "div(phi,U)") -
                    fvm::laplacian(fv_, nu_, U_, piso ? "laplacian(nu,U)" : "laplacian(nuEff,U)"));
    FvMatrix<Vec3>& UEqn = UEqn_.front();
    const bool final = control_.mode() == CouplingMode::pimple && final_outer;
    if (const auto alpha = control_.equation_relaxation("U", final)) UEqn.relax(*alpha);
    if (control_.momentum_predictor()) {
        // solve(UEqn == -grad(p)), keeping UEqn itself free of the pressure gradient for A and H.
        const std::vector<Vec3> saved = UEqn.source();
        UEqn.add_source(fvc::grad(fv_, p_, "grad(p)"));
        for (const auto& r : UEqn.solve(controls("U", final))) log_.solve(r);
        UEqn.source() = saved;
    }
}

void IncompressibleFlow::correct_pressure(bool final) {
    const PolyMesh& mesh = fv_.mesh();
    const FvMatrix<Vec3>& UEqn = UEqn_.front();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<scalar> rAU_cells = UEqn.A();
    for (auto& a : rAU_cells) a = 1.0 / a;
    const VolField<scalar> rAU = calculated_field<scalar>("(1|A(U))", mesh, rAU_cells);

    // HbyA = H/A, taking U's values on patches where U is fixed (OpenFOAM's constrainHbyA).
    std::vector<Vec3> HbyA_cells = UEqn.H();
    for (std::size_t i = 0; i < n; ++i) HbyA_cells[i] *= rAU_cells[i];
    VolField<Vec3> HbyA = calculated_field<Vec3>("HbyA", mesh, std::move(HbyA_cells));
    for (std::size_t p = 0; p < U_.n_patches(); ++p) {
        if (!U_.boundary(p).assignable()) HbyA.boundary(p).restore_values(U_.boundary(p).values());
    }

    // Rhie-Chow face flux with the ddt correction.
    std::vector<scalar> phiHbyA = fvc::flux(fv_, HbyA, "flux(HbyA)");
    const auto rAUf = fvc::interpolate(fv_, rAU, "interpolate((1|A(U)))");
    const auto ddtCorr = fvc::ddt_corr(fv_, U_, phi_, "ddt(U)");
    for (std::size_t f = 0; f < phiHbyA.size(); ++f) phiHbyA[f] += rAUf[f] * ddtCorr[f];
    if (!level_fixed(p_)) adjust_phi(phiHbyA, U_);

    const std::vector<scalar> p_prev(p_.cells().begin(), p_.cells().end());
    const auto div_phiHbyA = fvc::div(fv_, phiHbyA);
    for (int corr = 0; corr <= control_.n_non_orth(); ++corr) {
        const bool last = corr == control_.n_non_orth();
        auto pEqn = fvm::laplacian(fv_, rAU, p_, "laplacian((1|A(U)),p)") == div_phiHbyA;
        pEqn.set_reference(p_ref_cell_, p_ref_value_);
        for (const auto& r : pEqn.solve(controls("p", final && last))) log_.solve(r);
        if (last) {
            const auto pf = pEqn.flux();
            for (std::size_t f = 0; f < pf.size(); ++f) phi_.faces()[f] = phiHbyA[f] - pf[f];
        }
    }

    // Continuity errors (OpenFOAM's continuityErrs.H).
    const auto contErr = fvc::div(fv_, phi_.faces());
    const auto V = mesh.cell_volumes();
    scalar sum_local = 0, global = 0, total_volume = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sum_local += std::abs(contErr[i]) * V[i];
        global += contErr[i] * V[i];
        total_volume += V[i];
    }
    const scalar dt = fv_.time().delta_t();
    sum_local *= dt / total_volume;
    global *= dt / total_volume;
    cumulative_cont_err_ += global;
    log_.line("time step continuity errors : sum local = " + format_scalar(sum_local, 6) + ", global = " + format_scalar(global, 6) +
              ", cumulative = " + format_scalar(cumulative_cont_err_, 6));

    if (const auto alpha = control_.field_relaxation("p", final)) {
        auto p = p_.cells();
        for (std::size_t i = 0; i < n; ++i) p[i] = p_prev[i] + *alpha * (p[i] - p_prev[i]);
        p_.correct_boundary();
    }

    // U = HbyA - rAU grad(p)
    const auto gradp = fvc::grad(fv_, p_, "grad(p)");
    auto U = U_.cells();
    for (std::size_t i = 0; i < n; ++i) U[i] = HbyA.cells()[i] - rAU_cells[i] * gradp[i];
    U_.correct_boundary();
}

CourantNumber IncompressibleFlow::courant() const {
    const auto sum_phi = fvc::surface_sum_mag(fv_, phi_.faces());
    const auto V = fv_.mesh().cell_volumes();
    CourantNumber co;
    scalar total_phi = 0, total_v = 0;
    for (std::size_t i = 0; i < V.size(); ++i) {
        co.max = std::max(co.max, sum_phi[i] / V[i]);
        total_phi += sum_phi[i];
        total_v += V[i];
    }
    const scalar dt = fv_.time().delta_t();
    co.max *= 0.5 * dt;
    co.mean = 0.5 * total_phi / total_v * dt;
    return co;
}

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
}

void IncompressibleFlow::write(const std::string& time_name, int precision, bool binary) const {
    const auto dir = case_.root() / time_name;
    std::filesystem::create_directories(dir);
    write_file_atomic(dir / "U", write_vol_field(U_, time_name, precision, binary));
    write_file_atomic(dir / "p", write_vol_field(p_, time_name, precision, binary));
    write_file_atomic(dir / "phi", write_surface_field(phi_, time_name, precision, binary));
}

}  // namespace froude
