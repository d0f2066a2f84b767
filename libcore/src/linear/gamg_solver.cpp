// `solver GAMG;` mapped to hypre's BoomerAMG: one V-cycle preconditions CG for a symmetric matrix
// and BiCGStab otherwise, inside Froude's own Krylov loops so that the residual, its normalisation
// and the convergence test are OpenFOAM's and the log line reads "GAMG:  Solving for p, ...".
#include <array>

#include "krylov.hpp"
#include "linear_solvers.hpp"

namespace froude {

namespace {

constexpr std::array ignored_keys{"smoother",        "agglomerator",   "mergeLevels",          "nPreSweeps",
                                  "preSweepsLevelMultiplier", "maxPreSweeps", "nPostSweeps", "postSweepsLevelMultiplier",
                                  "maxPostSweeps",   "nFinestSweeps",  "directSolveCoarsest",  "scaleCorrection",
                                  "nVcycles",        "interpolateCorrection", "processorAgglomerator", "nMaxLevels"};

class Gamg final : public LinearSolver {
public:
    explicit Gamg(const SolverControls& c) : LinearSolver(c), settings_(gamg_settings(c.dict)) {}

    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) override {
        const bool symmetric = A.is_symmetric();
        const krylov::PreconditionerSource amg = [&]() -> const Preconditioner& {
            if (!amg_) {
                amg_ = std::make_unique<BoomerAmg>(settings_);
                if (!restored_.empty()) amg_->restore_setup_values(std::move(restored_));
            }
            amg_->update(A);
            return *amg_;
        };
        SolveReport rep = symmetric ? krylov::pcg(A, x, b, controls_, "GAMG", amg) : krylov::pbicgstab(A, x, b, controls_, "GAMG", amg);
        if (!noted_) {
            rep.note = gamg_note(controls_.field, symmetric ? "CG" : "BiCGStab");
            noted_ = true;
        }
        return rep;
    }
    SetupStats setup_stats() const override { return amg_ ? amg_->stats() : SetupStats{}; }
    std::vector<scalar> kept_state() const override { return amg_ ? amg_->setup_values() : std::vector<scalar>{}; }
    void restore_kept_state(std::vector<scalar> state) override {
        if (amg_) amg_->restore_setup_values(std::move(state));
        else restored_ = std::move(state);
    }

private:
    std::vector<scalar> restored_;  ///< a restart's hierarchy coefficients, until the AMG exists
    BoomerAmgSettings settings_;
    std::unique_ptr<BoomerAmg> amg_;
    bool noted_ = false;
};

}  // namespace

BoomerAmgSettings gamg_settings(const Dict* d) {
    BoomerAmgSettings s;
    if (!d) return s;
    s.cache_hierarchy = d->get_or<bool>("cacheAgglomeration", s.cache_hierarchy);
    s.max_coarse_size = d->get_or<label>("nCellsInCoarsestLevel", s.max_coarse_size);
    s.rebuild_tolerance = d->get_or<scalar>("amgRebuildTolerance", s.rebuild_tolerance);
    s.strong_threshold = d->get_or<scalar>("amgStrongThreshold", s.strong_threshold);
    if (s.max_coarse_size < 1) d->at("nCellsInCoarsestLevel").fail("nCellsInCoarsestLevel must be at least 1", "an integer >= 1");
    if (s.rebuild_tolerance < 0) d->at("amgRebuildTolerance").fail("amgRebuildTolerance must not be negative", "a number >= 0");
    if (s.strong_threshold <= 0 || s.strong_threshold >= 1) {
        d->at("amgStrongThreshold").fail("amgStrongThreshold must lie between 0 and 1", "a number in (0, 1)");
    }
    for (const char* key : ignored_keys) {
        if (const Entry* e = d->find(key)) e->mark_read();
    }
    return s;
}

std::string gamg_note(const std::string& field, const std::string& krylov_name) {
    return "GAMG for " + field + ": hypre BoomerAMG V-cycle (HMIS coarsening, l1-Gauss-Seidel) preconditioning " + krylov_name +
           "; OpenFOAM's agglomeration and smoother keys are not used";
}

void register_gamg_solver(LinearSolverRegistry& r) {
    r.add("GAMG", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<Gamg>(c); },
          ParamSchema("GAMG", "algebraic multigrid: hypre BoomerAMG preconditioning CG (symmetric) or BiCGStab")
              .optional("cacheAgglomeration", ParamKind::switch_value, "true", "keep the AMG hierarchy while the matrix changes little")
              .optional("nCellsInCoarsestLevel", ParamKind::integer, "10", "largest coarsest level")
              .optional("amgRebuildTolerance", ParamKind::number, "1",
                        "relative change of any one coefficient (|a - a_setup| / |a_setup|) that rebuilds the hierarchy")
              .optional("amgStrongThreshold", ParamKind::number, "0.25", "BoomerAMG strength threshold (0.5 suits 3-D)"));
}

}  // namespace froude
