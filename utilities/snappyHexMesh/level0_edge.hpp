#pragma once
// The cell size relative layer thicknesses refer to: OpenFOAM's level-0 edge length, the shortest
// edge of the mesh snappyHexMesh starts from (all its cells are level 0 here), kept beside the
// mesh in polyMesh/level0Edge as OpenFOAM keeps it, so a later run that only adds layers finds it.
#include <filesystem>
#include <optional>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude::snappy {

/// The mesh's shortest edge.
scalar shortest_edge(const PolyMesh& mesh);
/// The value in `mesh_dir`/level0Edge, if that file exists.
std::optional<scalar> read_level0_edge(const std::filesystem::path& mesh_dir);
/// Writes `mesh_dir`/level0Edge (a uniformDimensionedScalarField, metres).
void write_level0_edge(const std::filesystem::path& mesh_dir, scalar value);

}  // namespace froude::snappy
