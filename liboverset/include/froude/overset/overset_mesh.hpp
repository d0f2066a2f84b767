#pragma once
// What a solver main sees of overset (DESIGN.md: the solver plugs liboverset in; the flow
// algorithms see only libcore's CellCoupling). A case is overset when constant/dynamicMeshDict
// says `dynamicFvMesh dynamicOversetFvMesh;` (OpenFOAM's key). Then
//   <time>/zoneID                     numbers each cell's component grid (OpenFOAM's field);
//   fvSchemes oversetInterpolation    method inverseDistance | leastSquares | cellVolumeWeight
//                                     (computed as inverseDistance), and Froude's nLayers (2),
//                                     holeMargin (0 m) and maxOrphans (0);
// and update() computes the connectivity at the grids' current positions, hands it to the
// discretisation and logs one line; a solver whose grids move (MeshMotion, libcore) calls it
// after every move. The cellTypes field (0 calculated, 1 interpolated, 2 hole) and zoneID are written
// with the solution.
#include <memory>
#include <optional>
#include <string>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/case.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/schemes/fv_context.hpp"
#include "froude/overset/component_grids.hpp"
#include "froude/overset/connectivity.hpp"

namespace froude::overset {

class OversetMesh {
public:
    /// Whether constant/dynamicMeshDict asks for overset (dynamicFvMesh dynamicOversetFvMesh).
    static bool requested(Case& cs);
    /// Null unless the case asks for overset. Reads zoneID from `time_name` and the settings.
    static std::unique_ptr<OversetMesh> from_case(Case& cs, const PolyMesh& mesh, const BcRegistries& bcs,
                                                  const std::string& time_name, Log& log);
    OversetMesh(const PolyMesh& mesh, std::span<const scalar> zone_id, const std::string& zone_source,
                ConnectivitySettings settings);

    /// Connectivity at the current geometry, set into `fv` (its pattern is rebuilt); logs the counts.
    void update(FvContext& fv, Log& log);

    const ComponentGrids& grids() const { return grids_; }
    const CellCoupling& coupling() const { return *coupling_; }
    /// The coupling of the last update, shared (a moving run keeps it to compare with the next).
    std::shared_ptr<const CellCoupling> shared_coupling() const { return coupling_; }
    const ConnectivityReport& report() const { return report_; }
    /// 0 calculated, 1 interpolated, 2 hole, per cell (written with the solution).
    const VolField<scalar>& cell_types() const { return cell_types_; }
    /// The zoneID field read from the start time (from_case), written with the solution so that a
    /// run continues from any written time; null for an OversetMesh built from values.
    const VolField<scalar>* zone_id() const { return zone_id_ ? &*zone_id_ : nullptr; }

private:
    ComponentGrids grids_;
    Connectivity connectivity_;
    std::shared_ptr<const CellCoupling> coupling_;
    ConnectivityReport report_;
    VolField<scalar> cell_types_;
    std::optional<VolField<scalar>> zone_id_;
};

}  // namespace froude::overset
