#include "froude/vof/alpha_equation.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/algorithms/pressure_velocity.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/linear/cell_coupling.hpp"
#include "froude/vof/receptor_fraction.hpp"

namespace froude {

AlphaControls AlphaControls::from_dict(const Dict& d) {
    AlphaControls c;
    c.n_alpha_corr = d.get<label>("nAlphaCorr");
    if (c.n_alpha_corr < 1) d.at("nAlphaCorr").fail("must be at least 1", "nAlphaCorr >= 1");
    c.n_alpha_subcycles = d.get<label>("nAlphaSubCycles");
    if (c.n_alpha_subcycles < 1) d.at("nAlphaSubCycles").fail("must be at least 1", "nAlphaSubCycles >= 1 (1: no sub-cycling)");
    c.c_alpha = d.get<scalar>("cAlpha");
    if (c.c_alpha < 0) d.at("cAlpha").fail("must not be negative", "cAlpha >= 0 (1 usual; 0 no compression)");
    c.mules_corr = d.get_or<bool>("MULESCorr", false);
    if (d.get_or<bool>("alphaApplyPrevCorr", false)) d.at("alphaApplyPrevCorr").fail("not available yet", "alphaApplyPrevCorr no");
    for (const char* key : {"icAlpha", "scAlpha"}) {
        if (d.get_or<scalar>(key, 0.0) != 0) d.at(key).fail("isotropic and shear compression are not available yet", std::string(key) + " 0");
    }
    c.receptor_fractions = d.get_choice_or("receptorFractions", {"plane", "weights"}, "plane") == "plane" ? ReceptorFractions::plane : ReceptorFractions::weights;
    c.limiter = mules::Controls::from_dict(d);
    return c;
}

namespace {

/// The phase fraction's solver dictionary (exact name, then pattern), as OpenFOAM's solverDict.
const Dict& solver_dict(const Dict& solvers, const std::string& name) {
    const Entry* e = solvers.find(name);
    if (!e || !e->is_dict()) {
        solvers.at(name);  // the missing-key error, naming fvSolution's solvers
        e->fail("expected a dictionary of the phase fraction's controls", "\"" + name + ".*\" { nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; ... }");
    }
    return e->dict();
}

/// c0 + c1 alpha1 + c2 alpha1^n (the step's start) on the cells and on the faces of every
/// non-coupled patch (processor faces exchange the cells' values): alpha2 = 1 - alpha1, and
/// CrankNicolson's blend of the two levels.
VolField<scalar> linear_in_alpha(const std::string& name, const VolField<scalar>& alpha1, scalar c0, scalar c1, scalar c2) {
    const auto now = alpha1.cells();
    const auto old = c2 != 0 ? alpha1.old_time(1) : now;
    std::vector<scalar> cells(now.size());
    for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = c0 + c1 * now[i] + c2 * old[i];
    auto f = calculated_field<scalar>(name, alpha1.mesh(), std::move(cells));
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        if (f.boundary(p).coupled() || f.boundary(p).size() == 0) continue;
        const auto bnow = alpha1.boundary(p).values();
        const auto bold = c2 != 0 ? alpha1.old_boundary(1, p) : bnow;
        std::vector<scalar> v(bnow.size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = c0 + c1 * bnow[i] + c2 * bold[i];
        f.boundary(p).restore_values(v);
    }
    return f;
}

}  // namespace

void AlphaEquation::interpolate_receptors(VolField<scalar>& alpha1, const BcContext& ctx) const {
    // Overset: the receptors' fractions from their donors (the fluxes into them were masked or
    // balanced in their donors' grid): the weighted mean (receptors that donate settled first), then,
    // by default, the plane reconstruction where the donors hold the interface; in [0, 1] where
    // least-squares weights overshoot.
    const CellCoupling* c = fv_.cell_coupling();
    if (!c) return;
    auto a = alpha1.cells();
    froude::interpolate_receptors<scalar>(*c, a);
    if (controls_.receptor_fractions == ReceptorFractions::plane) reconstruct_receptor_fractions(fv_.mesh(), *c, a);
    for (const label r : c->receptors) {
        scalar& v = a[static_cast<std::size_t>(r)];
        v = std::clamp(v, scalar{0}, scalar{1});
    }
    alpha1.correct_boundary(ctx);
}

AlphaEquation::AlphaEquation(const FvContext& fv, const Dict& solvers, const TwoPhaseMixture& mixture, Log& log)
    : fv_(fv), solvers_(solvers), mixture_(mixture), log_(log),
      controls_(AlphaControls::from_dict(solver_dict(solvers, mixture.alpha1_name()))) {
    const DdtScheme& ddt = fv.ddt_scheme("ddt(alpha)");
    if (const auto* cn = dynamic_cast<const CrankNicolson*>(&ddt)) {
        if (controls_.n_alpha_subcycles > 1) {
            fv.schemes().lookup(SchemeSection::ddt, "ddt(alpha)").fail("CrankNicolson for the phase fraction does not sub-cycle (as in interFoam)", "Euler, or nAlphaSubCycles 1");
        }
        oc_coeff_ = cn->psi();
    } else if (ddt.n_old_times() != 1 || ddt.is_steady()) {
        fv.schemes().lookup(SchemeSection::ddt, "ddt(alpha)").fail("the phase fraction is advanced with Euler or CrankNicolson only", "Euler or CrankNicolson 0.9");
    }
    if (controls_.mules_corr) SolverControls::from_dict(solvers, mixture.alpha1_name(), true);
    // The convection schemes, checked now (an upwind-biased one needs some flux to be built).
    const std::vector<scalar> no_flux(static_cast<std::size_t>(fv.mesh().n_faces()), 0.0);
    fv.convection_scheme<scalar>("div(phi,alpha)", no_flux, nullptr);
    fv.convection_scheme<scalar>("div(phirb,alpha)", no_flux, nullptr);
}

std::string AlphaEquation::summary(const VolField<scalar>& alpha1) const {
    const auto a = alpha1.cells();
    const auto V = fv_.mesh().cell_volumes();
    scalar av = 0, vol = 0, lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < a.size(); ++i) {
        av += a[i] * V[i];
        vol += V[i];
        lo = std::min(lo, a[i]);
        hi = std::max(hi, a[i]);
    }
    const Communicator& comm = fv_.comm();
    const int d = log_.precision();
    return "Phase-1 volume fraction = " + format_scalar(comm.sum(av) / comm.sum(vol), d) + "  Min(" + alpha1.name() +
           ") = " + format_scalar(comm.min(lo), d) + "  Max(" + alpha1.name() + ") = " + format_scalar(comm.max(hi), d);
}

void AlphaEquation::solve(VolField<scalar>& alpha1, std::span<const scalar> phi, std::span<const scalar> phi_old, InterfaceProperties& interface,
                          bool final, const BcContext& ctx) {
    const PolyMesh& mesh = fv_.mesh();
    const auto n_faces = static_cast<std::size_t>(mesh.n_faces());
    // CrankNicolson psi: the flux and the fraction the high-order flux carries are off-centred to
    // cn = 1/(1 + psi) of the new level (interFoam's phiCN and cnCoeff), Euler on the run's first
    // step unless continuing a run.
    const Time& time = fv_.time();
    const scalar oc = (continuing_ || time.index() > time.start_index() + 1) ? oc_coeff_ : 0.0;
    const scalar cn = 1.0 / (1.0 + oc);
    std::vector<scalar> phi_cn_store;
    if (oc > 0) {
        phi_cn_store.resize(n_faces);
        for (std::size_t f = 0; f < n_faces; ++f) phi_cn_store[f] = cn * phi[f] + (1 - cn) * phi_old[f];
    }
    const std::span<const scalar> phiCN = oc > 0 ? std::span<const scalar>(phi_cn_store) : phi;
    // Compression coefficient per face, zero on non-coupled boundary faces.
    std::vector<scalar> phic(n_faces, 0.0);
    const auto magSf = mesh.face_mag_areas();
    for (std::size_t f = 0; f < static_cast<std::size_t>(mesh.n_internal_faces()); ++f) phic[f] = controls_.c_alpha * std::abs(phi[f] / magSf[f]);
    for (std::size_t p = 0; p < alpha1.n_patches(); ++p) {
        if (!alpha1.boundary(p).coupled()) continue;
        const Patch& patch = mesh.patches()[p];
        for (auto f = static_cast<std::size_t>(patch.start); f < static_cast<std::size_t>(patch.start + patch.size); ++f) {
            phic[f] = controls_.c_alpha * std::abs(phi[f] / magSf[f]);
        }
    }
    const std::vector<scalar> alpha0(alpha1.old_time(1).begin(), alpha1.old_time(1).end());
    const mules::Bounds bounds{0, 1};

    if (controls_.mules_corr) {
        // The bounded predictor: implicit Euler (whatever ddt(alpha) is), upwind.
        const auto upwind = make_upwind<scalar>(phiCN);
        auto eqn = fvm::ddt(fv_, alpha1, euler_ddt()) + fvm::div(fv_, phiCN, alpha1, *upwind);
        for (const auto& r : eqn.solve(SolverControls::from_dict(solvers_, alpha1.name(), final), ctx)) log_.solve(r);
        alpha_phi_ = eqn.flux();
        // The fraction rebuilt from the predictor's own fluxes, alpha0 - dt div(alphaPhi): it then
        // conserves the phase volume to round-off rather than to the linear solver's tolerance
        // (the two differ by the solver's residual; interFoam keeps the solved field).
        const auto div = fvc::div(fv_, alpha_phi_);
        const scalar dt = fv_.time().delta_t();
        for (std::size_t i = 0; i < div.size(); ++i) alpha1.cells()[i] = alpha0[i] - dt * div[i];
        alpha1.correct_boundary(ctx);
        interpolate_receptors(alpha1, ctx);
        log_.line(summary(alpha1));
        interface.correct(alpha1);
    }

    for (int corr = 0; corr < controls_.n_alpha_corr; ++corr) {
        const auto nHatf = interface.nHatf();
        std::vector<scalar> minus_phir(n_faces);
        for (std::size_t f = 0; f < n_faces; ++f) minus_phir[f] = -phic[f] * nHatf[f];
        const auto alpha2 = linear_in_alpha("alpha." + mixture_.phase2().name, alpha1, 1, -1, 0);
        // F = phi alpha_f + phir alpha2_f alpha_f (the compression term by div(phirb,alpha)).
        std::vector<scalar> compression = fvc::flux(fv_, minus_phir, alpha2, "div(phirb,alpha)");
        for (auto& v : compression) v = -v;
        compression = fvc::flux(fv_, compression, alpha1, "div(phirb,alpha)");
        std::vector<scalar> high = oc > 0 ? fvc::flux(fv_, phiCN, linear_in_alpha(alpha1.name() + "CN", alpha1, 0, cn, 1 - cn), "div(phi,alpha)") : fvc::flux(fv_, phi, alpha1, "div(phi,alpha)");
        for (std::size_t f = 0; f < n_faces; ++f) high[f] += compression[f];

        if (controls_.mules_corr) {
            std::vector<scalar> corr_flux(n_faces);
            for (std::size_t f = 0; f < n_faces; ++f) corr_flux[f] = high[f] - alpha_phi_[f];
            const std::vector<scalar> alpha10(alpha1.cells().begin(), alpha1.cells().end());
            log_.line("MULES: Correcting " + alpha1.name());
            mules::correct(fv_, alpha1, high, corr_flux, {}, bounds, controls_.limiter, ctx);
            interpolate_receptors(alpha1, ctx);
            // The second and later corrections are under-relaxed by one half.
            const scalar w = corr == 0 ? 1.0 : 0.5;
            if (corr > 0) {
                auto a = alpha1.cells();
                for (std::size_t i = 0; i < a.size(); ++i) a[i] = 0.5 * a[i] + 0.5 * alpha10[i];
                alpha1.correct_boundary(ctx);
            }
            for (std::size_t f = 0; f < n_faces; ++f) alpha_phi_[f] += w * corr_flux[f];
        } else {
            alpha_phi_ = std::move(high);
            log_.line("MULES: Solving for " + alpha1.name());
            mules::explicit_solve(fv_, alpha1, alpha0, phiCN, alpha_phi_, {}, bounds, controls_.limiter, ctx);
            interpolate_receptors(alpha1, ctx);
        }
        interface.correct(alpha1);
    }

    const scalar rho1 = mixture_.phase1().rho, rho2 = mixture_.phase2().rho;
    rho_phi_.resize(n_faces);
    for (std::size_t f = 0; f < n_faces; ++f) rho_phi_[f] = alpha_phi_[f] * (rho1 - rho2) + phiCN[f] * rho2;
    log_.line(summary(alpha1));
    if (const auto fluxes = overset_interface_flux(fv_, alpha_phi_); !fluxes.empty()) {
        // Phase 1 leaving each grid's calculated cells for its interpolated ones: what the interpolation
        // then holds (not a conserved quantity: the overset phase fraction's conservation error enters here).
        std::string line = "overset " + alpha1.name() + " flux into the fringes :";
        for (std::size_t z = 0; z < fluxes.size(); ++z) line += (z ? ", zone " : " zone ") + std::to_string(z) + " = " + format_scalar(fluxes[z].net, log_.precision());
        log_.line(line + " m^3/s");
    }
}

}  // namespace froude
