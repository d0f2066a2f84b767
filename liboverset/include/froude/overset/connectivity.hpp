#pragma once
// The overset connectivity of component grids at their current positions (the in-process
// Suggar-like step, DESIGN.md), in four passes:
//   1. holes: cells on the solid side of another grid's walls (or within holeMargin of them);
//      then cells covered by a higher-priority grid far enough inside it that the two grids'
//      fringes still find calculated donors: further from that grid's overset boundary than
//      n h + n h_b + h (h the cell's size, h_b the mean size of the other grid's boundary cells,
//      n the fringe layers), which leaves the finer grid to solve the overlap, except where that
//      grid's own cells lie within 2n + 1 layers of a body hole cut in it (its fringe round another
//      body needs the covered grid's cells as donors: bodies nearly touching);
//   2. fringes: the n layers of cells beside holes and at each grid's overset boundary become
//      receptors (interpolated);
//   3. donors: for each receptor the cell containing its centre in the other grids, not a hole,
//      calculated before interpolated, then the higher priority; last update's donor tried first;
//   4. weights over the donor and its face neighbours (inverseDistance or leastSquares).
// When the grids have moved, cells that were holes and are live now ("uncovered") get a donor
// stencil too, for the solver to set their values from before it solves.
// A receptor with no donor is an orphan: it is counted and located, it falls back to its own
// equation (a calculated cell whose overset faces act as zero gradient), and the update fails
// with a NumericalError listing them when there are more than maxOrphans.
#include <memory>
#include <string>
#include <vector>

#include "froude/core/linear/cell_coupling.hpp"
#include "froude/overset/component_grids.hpp"
#include "froude/overset/interpolation_weights.hpp"

namespace froude::overset {

struct ConnectivitySettings {
    WeightMethod method = WeightMethod::inverse_distance;
    label n_layers = 2;        ///< fringe layers (2 for a second-order stencil)
    scalar hole_margin = 0;    ///< fluid-side distance from a wall within which cells are holes too
    label max_orphans = 0;     ///< more orphans than this stop the run
    /// Cut lower-priority cells deep under a higher-priority grid (Froude's default); off, only walls cut
    /// holes and both grids stay calculated where they overlap (OpenFOAM's inverseDistance stencil):
    /// a wall-less component (a refinement box) then leaves the background whole and conserving.
    bool priority_holes = true;
};

struct ConnectivityReport {
    label holes = 0, receptors = 0, orphans = 0;
    label uncovered = 0;                ///< holes of the last update live now (a grid moved)
    label uncovered_without_donor = 0;  ///< of those, found no donor: their old values are kept
    scalar min_weight = 1;  ///< the smallest weight of all stencils (negative: leastSquares extrapolates)
    /// Wall time of the steps; `donors` includes the cells' location for CellCoupling::owned.
    double seconds_holes = 0, seconds_donors = 0, seconds_weights = 0;
    std::vector<label> orphan_cells;
    /// "Overset: 1200 holes, 310 receptors, 0 orphans, min weight 0.031; hole cut 0.002 s, donors 0.001 s, weights 0.001 s"
    std::string summary() const;
};

class Connectivity {
public:
    Connectivity(const ComponentGrids& grids, ConnectivitySettings settings);
    ~Connectivity();

    /// The cell types, donors and weights at the mesh's current geometry.
    std::shared_ptr<CellCoupling> update(ConnectivityReport& report);

private:
    const ComponentGrids& grids_;
    ConnectivitySettings settings_;
    std::vector<label> last_donor_;  ///< per cell: its donor at the last update, or -1
    std::vector<CellType> last_types_;  ///< the cell types of the last update (empty before the first)
};

}  // namespace froude::overset
