#pragma once
// Layer addition's view of the patches that get layers (layers.hpp has the rules): their faces
// and points with the addressing the layer phase walks (each point's faces, its neighbours along
// patch edges, the boundary face across each face edge), and the plan of how each point
// extrudes: the layers and thickness its patch asks for, its direction, whether it may extrude
// at all (stopped: it may not) and whether it starts from zero thickness (pinned).
#include <ostream>
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "mesh_motion.hpp"
#include "snappy_settings.hpp"

namespace froude::snappy {

scalar cos_deg(scalar degrees);

struct LayerPatch {
    std::vector<label> faces;           ///< mesh faces
    std::vector<label> face_patch;      ///< per layer face: mesh patch
    std::vector<Vec3> face_normal;      ///< per layer face: unit, out of the domain
    std::vector<label> face_index;      ///< per mesh face: index in faces, or -1
    std::vector<label> points;          ///< mesh points of the faces
    std::vector<label> local;           ///< per mesh point: index in points, or -1
    std::vector<label> pf_offsets, pf;  ///< per local point: its layer faces (indices in faces)
    std::vector<label> pe_offsets, pe;  ///< per local point: its neighbours along patch edges (local)
    std::vector<label> across_offsets, across;  ///< per layer face and edge: the boundary face across (-1: not two)
};

/// The faces of the patches flagged in `layer_patch` (one flag per patch).
LayerPatch make_layer_patch(const PolyMesh& mesh, const std::vector<char>& layer_patch);
/// One flag per patch: it asks for layers.
std::vector<char> layer_flags(const PolyMesh& mesh, const std::vector<LayerSpec>& spec);

/// Per layer point (local index).
struct PointExtrusion {
    std::vector<int> n_req;                 ///< layers asked for
    std::vector<scalar> total;              ///< overall thickness to aim at [m] (reduced near the medial axis)
    std::vector<scalar> requested;          ///< overall thickness asked for [m]
    std::vector<scalar> min_thick, ratio;   ///< minThickness [m], expansion ratio
    std::vector<char> stopped, pinned;
    std::vector<Vec3> dir;                  ///< unit extrusion direction, into the domain
};

/// The plan before any move: the patch's specification at each point (the most layers of its
/// faces), points stopped where the patch is not a simple sheet or the rim cannot slide (and
/// nGrow rings round them), pinned on sharp edges and warped faces, smoothed point normals
/// (projected onto the planes rim points slide in).
PointExtrusion plan_extrusion(const PolyMesh& mesh, const LayerPatch& lp, const std::vector<LayerSpec>& spec, const LayerControls& c, scalar scale,
                              std::ostream& log);

/// Makes the extrusion consistent: a face extrudes when none of its points is stopped; a point
/// under no extruded face stops; a point of a face left out whose edge meets another patch (the
/// rim, where layers slide) stops too; until nothing changes. `extrudes`: one flag per layer face.
void settle_extrusion(const PolyMesh& mesh, const LayerPatch& lp, std::vector<char>& stopped, std::vector<char>& extrudes);

/// Each point's thickness this iteration (the extrusion settled first): zero where stopped, the
/// plan's elsewhere, smoothed over the patch n_smooth times (pinned points start at zero, nothing
/// above the plan), and for an extruding point not below minThickness.
std::vector<scalar> taper_thickness(const PolyMesh& mesh, const LayerPatch& lp, PointExtrusion& x, int n_smooth, std::vector<char>& extrudes);

/// The extrusion directions with, where layers end (points of both an extruded and a wrapping
/// face), the direction of the mesh edge leaving the wall there if it is within 60 degrees of
/// the normal: the columns then follow the edge, and the wrapping cells' faces stay flat.
std::vector<Vec3> end_directions(const PolyMesh& mesh, const LayerPatch& lp, const PointNeighbours& nbrs, std::span<const Vec3> P0,
                                 const std::vector<Vec3>& dir, const std::vector<char>& stopped, const std::vector<char>& extrudes);

}  // namespace froude::snappy
