#pragma once
// A mesh of some of a mesh's cells (OpenFOAM's subsetMesh, and the cell removal of snappyHexMesh's
// castellation): faces between a kept and a removed cell become boundary faces of a chosen patch,
// and chosen internal faces between two kept cells become baffles (a boundary face on each side).
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct MeshSubset {
    PolyMesh mesh;
    std::vector<label> cell_map;   ///< new cell -> old cell
    std::vector<label> face_map;   ///< new face -> old face (a baffle's two faces map to one)
    std::vector<label> point_map;  ///< new point -> old point
};

/// The cells with keep[c] != 0. `patches` is the new patch list: the mesh's own patches first (in
/// their order), then any added ones; each face exposed by the removal goes to patch
/// face_patch[f] (InputError-free: a ContractError if it is negative), and an internal face
/// between two kept cells with face_patch[f] >= 0 becomes a baffle in that patch. A boundary face
/// of a kept cell stays in its patch, or moves to patch face_patch[f] if that is set. Points no
/// kept face uses are dropped; zones follow.
MeshSubset subset_mesh(const PolyMesh& mesh, std::span<const char> keep, std::span<const label> face_patch, std::vector<Patch> patches);

}  // namespace froude
