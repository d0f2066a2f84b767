#pragma once
// snappyHexMesh's layer addition (addLayersControls): the mesh is shrunk away from the patches
// that get layers by the layers' thickness, and the layers are inserted into the gap.
//  - Where layers may grow: not at points where the patch is not a simple sheet, nor on patch
//    edges sharper than featureAngle (nGrow more rings of faces stop with them); at the rim of
//    the layered patches a point slides on the next patch if it is planar there and the
//    extrusion direction is more than slipFeatureAngle off its normal, else it stops.
//  - Direction and thickness: point normals (area-weighted, smoothed nSmoothSurfaceNormals
//    times), thickness from the patch's layer specification, relative to the cell size if
//    relativeSizes; reduced where it exceeds maxThicknessToMedialRatio times the distance to the
//    medial axis (where wall fronts of directions more than minMedialAxisAngle apart meet, or
//    another, fixed patch is reached), on warped faces (maxFaceThicknessRatio), and smoothed
//    over the patch (nSmoothThickness) without growing.
//  - Shrinking: each point moves by its nearest layer point's displacement times
//    d_medial / (d_wall + d_medial), smoothed nSmoothNormals times, with the quality checks of
//    meshQualityControls (mesh_motion.hpp); points left thinner than minThickness get no layers.
//  - Insertion (layer_extrusion.hpp) and check: the faces of the new cells are checked, and the
//    patch faces under cells that fail stop extruding; the whole step is redone from the
//    snapped mesh (nLayerIter times at most, with the relaxed limits after nRelaxedIter).
// Froude's own method, after OpenFOAM's (its medial-axis mover differs in the detail).
#include <ostream>
#include <string>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "snappy_settings.hpp"

namespace froude::snappy {

struct PatchLayers {
    std::string patch;
    label faces = 0;
    int requested = 0;              ///< nSurfaceLayers
    label layer_cells = 0;          ///< cells added on the patch
    scalar thickness = 0;           ///< average overall thickness reached [m]
    scalar requested_thickness = 0; ///< average asked for [m]
};

struct LayerReport {
    std::vector<PatchLayers> patches;
    int iterations = 0;
    label faces_in_error = 0;  ///< in the new cells after the last iteration (0 when it converged)
};

/// Adds layers to `mesh` (snapped) as `s.layer_controls` asks; `cell_size` is the size the
/// relative thicknesses refer to (OpenFOAM's level-0 edge length, level0_edge.hpp).
void add_layers(PolyMesh& mesh, const Settings& s, scalar cell_size, std::ostream& log, LayerReport& report);

}  // namespace froude::snappy
