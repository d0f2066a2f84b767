#pragma once
// Distance from each cell centre to the nearest wall face (OpenFOAM's wallDist y), exact: the wall
// faces of every process (patches of type wall or in group wall), split into triangles about their
// centres, in an AABB tree (mesh/triangle_distance.hpp). OpenFOAM's meshWave is an approximation of
// this; Froude computes it exactly whatever wallDist's method says. Recompute after the mesh moves.
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

/// True for the patches wall distance measures from.
bool is_wall_patch(const Patch& p);

/// Per cell of this process's mesh; infinite if the whole case has no wall.
std::vector<scalar> wall_distance(const PolyMesh& mesh, const Communicator& comm);

/// Per boundary face (index f - n_internal_faces): the wall distance of its owner cell's centre
/// as wall functions use it, OpenFOAM's nearWallDist: on a wall patch the distance to the nearest
/// of the patch's faces sharing a point with the face (a corner cell takes its nearer wall);
/// elsewhere n . (C_f - C_P).
std::vector<scalar> near_wall_distance(const PolyMesh& mesh);

}  // namespace froude
