#pragma once
// hypre's BoomerAMG as a preconditioner: one V-cycle per application (private to the linear-solver
// files; hypre's headers stay inside boomer_amg.cpp).
//
// The hierarchy is the expensive part (coarsening, interpolation, Galerkin products) and is kept
// between solves while the matrix changes little, as OpenFOAM's GAMG keeps its agglomeration
// (cacheAgglomeration): it is rebuilt only when
//     |a - a_setup| > rebuildTolerance |a_setup|     for some coefficient,
// or the pattern changed. Between rebuilds the whole hierarchy, its finest level included, stays
// that of a_setup: a preconditioner for the new matrix built from a nearby one, symmetric positive
// definite, so CG converges, only in more iterations as the matrices drift apart. (Updating the
// finest level alone, as Froude first did, left the l1-Gauss-Seidel smoother with the set-up's row
// norms against the new coefficients: on pitzDaily with kOmegaSST a tolerance of 4 then took 12 117
// CG iterations in 382 solves, against 1196 now.) The default tolerance, 1 (a coefficient doubled
// or halved), catches a two-phase pressure matrix whose faces the interface crosses (the density
// ratio, a factor 1000) and lets a turbulent SIMPLE run keep its hierarchy while nut drifts near
// the walls (pitzDaily kOmegaSST: 125 hierarchies for 381 solves, 5.6 s). Steady RANS runs gain from
// more (4: 38 hierarchies, 1196 CG iterations, 5.0 s; kEpsilon unchanged); OpenFOAM's stokesI wave
// tutorial moved by 2 % of the wave height with 4 (its p_rghFinal is GAMG), so the default stays 1.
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
