#pragma once
// blockMesh: hexahedral blocks from system/blockMeshDict (vertices, hex blocks with cell counts,
// simpleGrading/edgeGrading with multi-section grading, arc/polyLine/spline edges, named
// zones, boundary patches, defaultPatch), merged into one polyMesh numbered as OpenFOAM's
// blockMesh numbers it: points in order of first appearance block by block, cells block by block
// (i fastest, then j, k), internal faces in upper-triangular order, boundary faces patch by patch.
#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// Builds the mesh a blockMeshDict describes. InputError (file:line, key) on bad input.
PolyMesh block_mesh(const Dict& block_mesh_dict);

}  // namespace froude
