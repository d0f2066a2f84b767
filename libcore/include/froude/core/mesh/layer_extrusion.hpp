#pragma once
// Inserting prism layers under boundary faces (the topology step of snappyHexMesh's layer
// addition, as OpenFOAM's addPatchCellLayer does it). The mesh has already been moved away from
// the wall (its points on the extruded faces sit at the top of their layers); each such point
// gets copies between the top and its wall position, and every extruded face a stack of cells
// down to the wall. A point may have fewer layers than its faces (none at all where layers stop):
// the stack's cells then collapse at that point, as OpenFOAM's do, so layers end in wedges
// rather than steps. Where a face of a "wrapping" patch is not extruded but some of its points
// are, the face keeps to the wall (it takes their wall copies) and its cell wraps round the end
// of the layers: the stacks' side faces there are shared with it, and the mesh faces along the
// edges between two such faces take the points' columns (OpenFOAM's layer termination). Each
// extruded face keeps its patch (the new wall face is in it); the side faces of a stack at the
// rim go to the patch of the face across that edge if it does not wrap (a symmetry plane, along
// which the layers slide), and inside it they join the neighbouring stack.
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct LayerExtrusion {
    std::vector<label> faces;        ///< the boundary faces to extrude (each at most once)
    std::vector<int> point_layers;   ///< per mesh point: layers below it (0: it stays as it is)
    std::vector<Vec3> wall;          ///< per mesh point with layers: where its copy on the wall goes
    std::vector<scalar> expansion;   ///< per mesh point with layers: thickness ratio of a layer to the one below
    std::vector<char> wrap_patches;  ///< per patch: its non-extruded faces wrap round layered points (empty: none does)
};

struct LayeredMesh {
    PolyMesh mesh;
    std::vector<label> cell_map;    ///< new cell -> old cell (a layer cell: the cell it was added under)
    std::vector<label> face_map;    ///< new face -> old face (the new wall face: the extruded face), -1 for new
    std::vector<label> layer_face;  ///< per new cell: the extruded face (old label) it stands on, -1 for an old cell
    std::vector<int> layer;         ///< per new cell: its layer counted from the wall (1 ...), 0 for an old cell
    std::vector<label> wrapped;     ///< old faces that wrap round layer ends (their cells keep their labels)
};

/// Adds the layers `x` asks for to `mesh` (its points on extruded faces at the top of their
/// layers). A face gets as many layers as the most of its points; faces whose points all have
/// none stay as they are. Old points and cells keep their labels; the new points and the layer
/// cells follow. ContractError if a point with layers is on no extruded face, an edge of an
/// extruded or wrapping face with layers at either end is not shared by exactly two boundary
/// faces, or a wrapping face meets a non-wrapping, non-extruded one at such an edge.
LayeredMesh add_layers(const PolyMesh& mesh, const LayerExtrusion& x);

/// Position of layer level k of n from the wall (0) to the top (n), for expansion ratio r: the
/// fraction of the total thickness below it.
scalar layer_fraction(int k, int n, scalar r);

}  // namespace froude
