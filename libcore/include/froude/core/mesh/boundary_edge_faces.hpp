#pragma once
// A mesh's boundary seen as a surface: the boundary faces meeting at each edge of chosen faces
// (two on a closed manifold boundary; more at a baffle's root), keyed by edge_key.
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// For each edge of `faces` (boundary faces of `mesh`), the boundary faces using it, in
/// increasing order.
std::unordered_map<std::uint64_t, std::vector<label>> boundary_faces_on_edges(const PolyMesh& mesh, std::span<const label> faces);

}  // namespace froude
