#pragma once
// hypre's BoomerAMG as a preconditioner: one V-cycle per application (private to the linear-solver
// files; hypre's headers stay inside boomer_amg.cpp).
//
// The hierarchy is the expensive part (coarsening, interpolation, Galerkin products) and is kept
// between solves while the matrix changes little, as OpenFOAM's GAMG keeps its agglomeration
// (cacheAgglomeration): each update copies the new coefficients into the finest level, which the
// V-cycle's smoother uses, and rebuilds the coarse levels only when
//     |a - a_setup| > rebuildTolerance |a_setup|     for some coefficient,
// or the pattern changed. CG stays correct with a stale hierarchy (the preconditioner is still
// symmetric positive definite, only less sharp), but a local change matters: a two-phase pressure
// matrix changes by the density ratio on the faces the interface crosses, a few per cent of the
// sum, and a hierarchy kept over that cost six times the CG iterations. The default tolerance, 1
// (a coefficient doubled or halved), catches those (a factor 1000) and lets a turbulent SIMPLE
// run keep its hierarchy while nut drifts by tens of per cent near the walls: on pitzDaily with
// kOmegaSST 125 hierarchies for 382 solves instead of 381 with 0.05, 3 % more CG iterations,
// 35 % less run time; the refined damBreak (GAMG) is unchanged (1430 hierarchies for 1439 steps).
#include <memory>
#include <vector>

#include "froude/core/linear/csr_matrix.hpp"
#include "froude/core/linear/linear_solver.hpp"
#include "froude/core/linear/preconditioner.hpp"

namespace froude {

struct BoomerAmgSettings {
    bool cache_hierarchy = true;        ///< OpenFOAM's cacheAgglomeration
    scalar rebuild_tolerance = 1.0;     ///< relative change of any one coefficient that forces a new hierarchy
    label max_coarse_size = 10;         ///< OpenFOAM's nCellsInCoarsestLevel
    scalar strong_threshold = 0.25;     ///< hypre's strength-of-connection threshold
};

class BoomerAmg final : public Preconditioner {
public:
    explicit BoomerAmg(BoomerAmgSettings settings);
    ~BoomerAmg() override;
    BoomerAmg(const BoomerAmg&) = delete;
    BoomerAmg& operator=(const BoomerAmg&) = delete;

    /// Takes A's current coefficients, rebuilding the hierarchy if the rule above says so.
    void update(const CsrMatrix& A);
    /// The coefficients the current hierarchy was built from (empty before the first update).
    const std::vector<scalar>& setup_values() const { return setup_values_; }
    /// A restart's setup_values(): the first update builds the hierarchy from them (when they fit
    /// its matrix) and then applies the rebuild rule to the matrix as usual.
    void restore_setup_values(std::vector<scalar> values) { restored_values_ = std::move(values); }
    void precondition(std::span<const scalar> r, std::span<scalar> w) const override;
    const SetupStats& stats() const { return stats_; }

private:
    struct Hypre;
    void setup(std::span<const scalar> values);
    BoomerAmgSettings settings_;
    std::unique_ptr<Hypre> h_;
    std::shared_ptr<const CsrPattern> pattern_;
    std::vector<scalar> setup_values_, restored_values_;
    SetupStats stats_;
};

}  // namespace froude
