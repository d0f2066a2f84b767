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

/// One patch's layers (addLayersControls, the patch's own keys in `layers` over the global ones):
/// the thicknesses as resolved from whichever two of firstLayerThickness, finalLayerThickness,
/// thickness and expansionRatio are given; relative to the local cell size if relativeSizes.
struct LayerSpec {
    int n_layers = 0;
    scalar expansion_ratio = 1;
    scalar first_thickness = 0;  ///< the layer at the wall
    scalar total_thickness = 0;
    scalar min_thickness = 0;    ///< below this the point gets no layers
};

/// addLayersControls.
struct LayerControls {
    bool relative_sizes = true;
    scalar feature_angle = 60;       ///< degrees: patch edges sharper than this stop the layers
    scalar slip_feature_angle = 30;  ///< degrees: a rim point slides on the next patch if its extrusion is this far off that patch's normal
    int n_grow = 0;
    int n_relax_iter = 5;
    int n_smooth_surface_normals = 1, n_smooth_normals = 3, n_smooth_thickness = 10;
    scalar max_face_thickness_ratio = 0.5;
    scalar max_thickness_to_medial_ratio = 0.3;
    scalar min_medial_axis_angle = 90;  ///< degrees
    int n_layer_iter = 50, n_relaxed_iter = 20;
    std::string specification;       ///< how the thickness was given, for the log
    const Dict* layers = nullptr;    ///< the `layers` dictionary (patch names or patterns)
    const Dict* dict = nullptr;      ///< addLayersControls (for the per-patch keys' defaults)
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
    LayerControls layer_controls;
    MotionQualityLimits quality;
    MotionQualityLimits relaxed_quality;  ///< meshQualityControls with its `relaxed` keys over it
};

/// The layers addLayersControls asks for on a patch named `patch` (n_layers 0 if none): its entry
/// in `layers` (exact name, else the last matching pattern) over the global keys. InputError
/// naming the key if the thickness is not given by a valid pair of keys.
LayerSpec layer_spec(const LayerControls& c, const std::string& patch);

/// Reads `dict` (snappyHexMeshDict; it must outlive the settings, which point into it for
/// errors); surfaces from `tri_surface_dir`. InputError naming the key of
/// anything wrong, or of a feature Froude does not have yet (surface refinement levels above 0).
Settings read_settings(const Dict& dict, const std::filesystem::path& tri_surface_dir);

}  // namespace froude::snappy
