#include "froude/core/algorithms/pimple_control.hpp"

#include <algorithm>
#include <limits>

#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

PimpleControl::PimpleControl(const Dict& fv_solution, const PolyMesh& mesh) : fv_solution_(fv_solution), mesh_(mesh) {
    for (const auto& [name, mode] : {std::pair{"PIMPLE", CouplingMode::pimple}, std::pair{"PISO", CouplingMode::piso},
                                     std::pair{"SIMPLE", CouplingMode::simple}}) {
        if (const Dict* d = fv_solution.sub_or_null(name)) {
            dict_ = d;
            name_ = name;
            mode_ = mode;
            break;
        }
    }
    if (!dict_) fv_solution.fail("no pressure-velocity controls", "a PIMPLE, PISO or SIMPLE dictionary");
    const Dict& d = *dict_;
    if (mode_ == CouplingMode::pimple) n_outer_ = d.get_or<label>("nOuterCorrectors", 1);
    if (mode_ != CouplingMode::simple) n_corr_ = d.get_or<label>("nCorrectors", 1);
    n_non_orth_ = d.get_or<label>("nNonOrthogonalCorrectors", 0);
    momentum_predictor_ = d.get_or<bool>("momentumPredictor", true);
    consistent_ = d.get_or<bool>("consistent", false);
    if (mode_ == CouplingMode::pimple) turb_on_final_only_ = d.get_or<bool>("turbOnFinalIterOnly", true);
    if (const Dict* rc = d.sub_or_null("residualControl")) {
        if (mode_ == CouplingMode::pimple) {
            for (std::size_t i = 0; i < rc->size(); ++i) {
                const Entry& e = rc->entry(i);
                const std::string& key = e.key();
                if (!e.is_dict()) e.fail("PIMPLE's residual control for '" + key + "' must be a dictionary", "{ tolerance <t>; relTol <r>; }");
                e.dict().get<scalar>("tolerance");
                e.dict().get<scalar>("relTol");
            }
        }
        // Entries for fields this solver does not solve (k, epsilon) are not typos.
        if (mode_ != CouplingMode::piso) rc->mark_all_read();
    }
    if (n_outer_ < 1) d.at("nOuterCorrectors").fail("nOuterCorrectors must be at least 1", "an integer >= 1");
    if (n_corr_ < 1) d.at("nCorrectors").fail("nCorrectors must be at least 1", "an integer >= 1");
    if (n_non_orth_ < 0) d.at("nNonOrthogonalCorrectors").fail("nNonOrthogonalCorrectors must not be negative", "an integer >= 0");
}

std::pair<label, scalar> PimpleControl::pressure_reference(bool needed, const Communicator& comm, std::span<const label> global_cells) const {
    const Dict& d = *dict_;
    const scalar value = d.get_or<scalar>("pRefValue", 0.0);
    if (const Entry* e = d.find("pRefCell")) {
        const label cell = e->get<label>();
        const long long n_total = comm.sum(static_cast<long long>(mesh_.n_cells()));
        if (cell < 0 || cell >= n_total) {
            e->fail("pRefCell " + std::to_string(cell) + " is not a cell of the mesh", "a cell index in [0, " + std::to_string(n_total - 1) + "]");
        }
        if (global_cells.empty()) {
            FROUDE_REQUIRE(comm.size() == 1, "pRefCell in a parallel run needs the processor's cellProcAddressing");
            return {cell, value};
        }
        const auto it = std::find(global_cells.begin(), global_cells.end(), cell);
        return {it == global_cells.end() ? -1 : static_cast<label>(it - global_cells.begin()), value};
    }
    if (const Entry* e = d.find("pRefPoint")) {
        const Vec3 x = e->get<Vec3>();
        // The cell whose centre is nearest to the point (the lowest rank's on a tie).
        label best = -1;
        scalar best_d = std::numeric_limits<scalar>::max();
        const auto C = mesh_.cell_centres();
        for (std::size_t c = 0; c < C.size(); ++c) {
            const scalar dist = mag_sqr(C[c] - x);
            if (dist < best_d) {
                best_d = dist;
                best = static_cast<label>(c);
            }
        }
        const scalar nearest = comm.min(best_d);
        const scalar owner = comm.min(best_d == nearest ? static_cast<scalar>(comm.rank()) : std::numeric_limits<scalar>::max());
        return {static_cast<scalar>(comm.rank()) == owner ? best : -1, value};
    }
    if (needed) {
        InputErrorInfo info;
        info.pos = d.pos();
        info.message = "the pressure level is not fixed by any boundary condition (all-Neumann): the pressure equation is singular";
        info.key_path = d.path();
        info.expected = "pRefCell <cell> or pRefPoint (x y z), and pRefValue, in " + name_;
        info.hint = "or give p a fixedValue (or totalPressure) condition on an outlet";
        throw InputError(std::move(info));
    }
    return {-1, value};
}

std::string PimpleControl::banner() const {
    const Dict* rc = dict_->sub_or_null("residualControl");
    std::string s;
    if (mode_ == CouplingMode::simple) {
        if (!rc || rc->keys().empty()) return "SIMPLE: no convergence criteria found. Calculations will run for the steps of controlDict\n";
        s = "SIMPLE: convergence criteria\n";
        // By position: a pattern key ("(k|epsilon)") is no name to look up.
        for (std::size_t i = 0; i < rc->size(); ++i) {
            s += "    field " + rc->entry(i).key() + "\t tolerance " + format_scalar(rc->entry(i).get<scalar>(), 6) + "\n";
        }
        return s;
    }
    if (mode_ == CouplingMode::piso || n_outer_ == 1) return name_ + ": Operating solver in PISO mode\n";
    if (!rc || rc->keys().empty()) {
        return name_ + ": no residual control data found. Calculations will employ " + std::to_string(n_outer_) + " corrector loops\n";
    }
    s = name_ + ": max iterations = " + std::to_string(n_outer_) + "\n";
    for (std::size_t i = 0; i < rc->size(); ++i) {
        const Dict& f = rc->entry(i).dict();
        s += "    field " + rc->entry(i).key() + "\t: relTol " + format_scalar(f.get<scalar>("relTol"), 6) + ", tolerance " +
             format_scalar(f.get<scalar>("tolerance"), 6) + "\n";
    }
    return s;
}

const Dict* PimpleControl::outer_residual_control() const {
    return mode_ == CouplingMode::pimple ? dict_->sub_or_null("residualControl") : nullptr;
}

bool PimpleLoop::criteria_satisfied(const StepResidualHistory& residuals) {
    const Dict* rc = control_.outer_residual_control();
    if (corr_ == 1 || !rc || final()) return false;
    const bool store = corr_ == 2;  // OpenFOAM stores the step's initial residuals at iteration 2
    bool achieved = true, checked = false;
    for (const auto& [field, r] : residuals) {
        const Entry* e = rc->find(field);
        if (!e) continue;
        checked = true;
        const scalar tolerance = e->dict().get<scalar>("tolerance"), rel_tol = e->dict().get<scalar>("relTol");
        const bool abs_check = r.latest < tolerance;
        bool rel_check = false;
        if (store) {
            stored_initial_[e->key()] = r.first;
        } else {
            rel_check = r.latest / (stored_initial_[e->key()] + 1e-300) < rel_tol;
        }
        achieved = achieved && (abs_check || rel_check);
    }
    return checked && achieved;
}

bool PimpleLoop::next(const StepResidualHistory& residuals, const std::function<void(const std::string&)>& log) {
    ++corr_;
    const int n = control_.n_outer();
    const bool controlled = control_.outer_residual_control() != nullptr;
    auto finish = [&] {
        corr_ = 0;
        converged_ = false;
        stored_initial_.clear();
        return false;
    };
    if (corr_ == n + 1) {
        if (controlled && n != 1) log(control_.dict_name() + ": not converged within " + std::to_string(n) + " iterations");
        return finish();
    }
    if (converged_) {
        log(control_.dict_name() + ": converged in " + std::to_string(corr_ - 1) + " iterations");
        return finish();
    }
    if (criteria_satisfied(residuals)) converged_ = true;  // this iteration is the final one
    if (n > 1) log(control_.dict_name() + ": iteration " + std::to_string(corr_));
    return true;
}

bool PimpleControl::residuals_converged(const std::map<std::string, scalar>& initial) const {
    const Dict* rc = dict_->sub_or_null("residualControl");
    if (!rc || mode_ != CouplingMode::simple) return false;
    bool any = false;
    for (const auto& [field, r] : initial) {
        const Entry* e = rc->find(field);
        if (!e) continue;
        any = true;
        if (!(r < e->get<scalar>())) return false;
    }
    return any;
}

std::optional<scalar> PimpleControl::relaxation(const char* kind, const std::string& field, bool final) const {
    const Dict* rf = fv_solution_.sub_or_null("relaxationFactors");
    if (!rf) return std::nullopt;
    const Dict* d = rf->sub_or_null(kind);
    if (!d) {
        // The older flat form (relaxationFactors { p 0.3; U 0.7; }) holds field and equation factors alike.
        if (rf->sub_or_null("fields") || rf->sub_or_null("equations")) return std::nullopt;
        d = rf;
    }
    if (final) {
        if (const Entry* e = d->find(field + "Final")) return e->get<scalar>();
    }
    if (const Entry* e = d->find(field)) return e->get<scalar>();
    return std::nullopt;
}

std::optional<scalar> PimpleControl::equation_relaxation(const std::string& field, bool final) const {
    return relaxation("equations", field, final);
}
std::optional<scalar> PimpleControl::field_relaxation(const std::string& field, bool final) const {
    return relaxation("fields", field, final);
}

}  // namespace froude
