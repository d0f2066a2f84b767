#include "froude/core/mesh/boundary_edge_faces.hpp"

namespace froude {

std::unordered_map<std::uint64_t, std::vector<label>> boundary_faces_on_edges(const PolyMesh& mesh, std::span<const label> faces) {
    std::unordered_map<std::uint64_t, std::vector<label>> edge_faces;
    for (const label f : faces) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) edge_faces.try_emplace(edge_key(pts[i], pts[(i + 1) % pts.size()]));
    }
    for (label f = mesh.n_internal_faces(); f < mesh.n_faces(); ++f) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const auto it = edge_faces.find(edge_key(pts[i], pts[(i + 1) % pts.size()]));
            if (it != edge_faces.end()) it->second.push_back(f);
        }
    }
    return edge_faces;
}

}  // namespace froude
