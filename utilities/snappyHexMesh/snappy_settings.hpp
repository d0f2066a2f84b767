#pragma once
// snappyHexMeshDict as Froude reads it: the geometry, the surfaces to mesh with their patches and
// levels, and the controls of each phase (OpenFOAM's keys and meaning).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/motion_quality.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/mesh/searchable_surface.hpp"
#include "froude/core/mesh/surface_features.hpp"

namespace froude::snappy {

/// A surface of refinementSurfaces: its geometry, levels, and the patch each region becomes.
struct MeshedSurface {
    const SearchableSurface* surface = nullptr;
    int min_level = 0, max_level = 0;
    std::vector<std::string> patch_names;  ///< per region
    std::vector<std::string> patch_types;  ///< per region (patchInfo type; wall by default)
};

/// snapControls.
struct SnapControls {
    int n_smooth_patch = 3;
    double tolerance = 2;
    int n_solve_iter = 30;
    int n_relax_iter = 5;
    int n_feature_snap_iter = 10;
    bool implicit_feature_snap = false, explicit_feature_snap = true;
};

struct Settings {
    bool castellated = true, snap = true, add_layers = false;
    std::vector<std::unique_ptr<SearchableSurface>> geometry;
    std::vector<MeshedSurface> surfaces;
    Vec3 location_in_mesh{};
    const Entry* location_entry = nullptr;
    label max_global_cells = 0;
    scalar planar_angle = 30;      ///< degrees (castellatedMeshControls planarAngle, else resolveFeatureAngle)
    scalar merge_tolerance = 1e-6;  ///< of the mesh's bounding-box size
    bool has_features = false;      ///< castellatedMeshControls names feature-edge files
    std::vector<FeatureEdges> features;  ///< their edges (constant/triSurface/<file>)
    scalar feature_angle = 30;      ///< degrees: resolveFeatureAngle; surface normals further apart meet at a feature
    SnapControls snap_controls;
    MotionQualityLimits quality;
};

/// Reads `dict` (snappyHexMeshDict; it must outlive the settings, which point into it for
/// errors); surfaces from `tri_surface_dir`. InputError naming the key of
/// anything wrong, or of a feature Froude does not have yet (surface refinement levels above 0).
Settings read_settings(const Dict& dict, const std::filesystem::path& tri_surface_dir);

}  // namespace froude::snappy
