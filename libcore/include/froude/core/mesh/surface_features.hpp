#pragma once
// Feature edges of a triangulated surface, as OpenFOAM's surfaceFeatureExtract finds them: edges
// where the surface turns by more than 180 - includedAngle degrees (external if convex, internal if
// concave), edges between regions (flat if the surface does not turn there), open edges (one
// triangle) and multiply connected ones (more than two), then subsets and trims. The result is the
// edge mesh snappyHexMesh reads (constant/triSurface/<name>.eMesh).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "froude/core/mesh/tri_surface.hpp"

namespace froude {

struct FeatureSettings {
    double included_angle = 150;  ///< degrees; 180 selects every edge, 0 none
    bool non_manifold_edges = true;
    bool open_edges = true;
    std::optional<std::pair<Vec3, Vec3>> inside_box;   ///< keep edges whose midpoint is inside
    std::optional<std::pair<Vec3, Vec3>> outside_box;  ///< drop edges whose midpoint is inside
    label min_elem = 0;   ///< trimFeatures: drop connected sets of fewer edges
    double min_len = 0;   ///< trimFeatures: drop connected sets shorter than this
};

enum class FeatureKind { external, internal, flat, open, multiple };

struct FeatureEdges {
    std::vector<Vec3> points;
    std::vector<std::array<label, 2>> edges;  ///< sorted by kind, in FeatureKind's order
    std::vector<FeatureKind> kinds;
    label region_edges = 0;  ///< of the edges, those between two regions (flat, external or internal)
    /// Points where three or more edges meet: convex if all their edges are external, concave if
    /// all internal, mixed otherwise (OpenFOAM's classification).
    label convex_points = 0, concave_points = 0, mixed_points = 0;
    label count(FeatureKind k) const;
};

/// `surface`'s triangles are taken as outward-facing if the closed surface encloses a positive
/// volume with them, else as inward-facing (external and internal follow the enclosed side).
FeatureEdges extract_feature_edges(const TriSurface& surface, const FeatureSettings& settings);

/// The edge mesh in OpenFOAM's featureEdgeMesh format (ASCII), its object named `object`.
std::string edge_mesh_text(const FeatureEdges& features, const std::string& object);
/// Reads an edge mesh (constant/triSurface/<name>.eMesh, OpenFOAM's featureEdgeMesh, ASCII or
/// binary); kinds are not stored there (all external). InputError naming the file if malformed.
FeatureEdges read_edge_mesh(const std::filesystem::path& file);

/// The edges as a Wavefront OBJ (v and l lines), for viewing.
std::string edge_mesh_obj(const FeatureEdges& features);

}  // namespace froude
