#include "froude/core/mesh/layer_extrusion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "froude/core/mesh/boundary_edge_faces.hpp"
#include "froude/core/mesh/mesh_assembly.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

scalar layer_fraction(int k, int n, scalar r) {
    if (n <= 0) return 0;
    if (std::abs(r - 1) < 1e-9) return static_cast<scalar>(k) / n;
    return (std::pow(r, k) - 1) / (std::pow(r, n) - 1);
}

LayeredMesh add_layers(const PolyMesh& mesh, const LayerExtrusion& x) {
    const std::size_t np = static_cast<std::size_t>(mesh.n_points());
    FROUDE_REQUIRE(x.point_layers.size() == np && x.wall.size() == np && x.expansion.size() == np, "one layer count, wall point and expansion ratio per point");
    // Each extruded face's stack: its layer count and first layer cell.
    std::vector<int> face_layers(static_cast<std::size_t>(mesh.n_faces()), 0);
    std::vector<label> first_cell(static_cast<std::size_t>(mesh.n_faces()), -1);
    std::vector<char> on_extruded(np, 0);
    label n_cells = mesh.n_cells();
    for (const label f : x.faces) {
        FROUDE_REQUIRE(f >= mesh.n_internal_faces() && f < mesh.n_faces(), "extruded faces are boundary faces");
        int n = 0;
        for (const label p : mesh.face(f)) {
            n = std::max(n, x.point_layers[static_cast<std::size_t>(p)]);
            on_extruded[static_cast<std::size_t>(p)] = 1;
        }
        face_layers[static_cast<std::size_t>(f)] = n;
        if (n > 0) {
            first_cell[static_cast<std::size_t>(f)] = n_cells;
            n_cells += n;
        }
    }
    // New points: levels 0 (wall) .. n-1 of each point with n layers; level n is the point itself.
    std::vector<label> first_copy(np, -1);
    std::vector<Vec3> points(mesh.points().begin(), mesh.points().end());
    for (std::size_t p = 0; p < np; ++p) {
        const int n = x.point_layers[p];
        if (n <= 0) continue;
        FROUDE_REQUIRE(on_extruded[p], "a point with layers is on an extruded face");
        first_copy[p] = static_cast<label>(points.size());
        const Vec3 top = mesh.points()[p];
        for (int k = 0; k < n; ++k) points.push_back(x.wall[p] + layer_fraction(k, n, x.expansion[p]) * (top - x.wall[p]));
    }
    auto level = [&](label p, int k) {
        const int n = x.point_layers[static_cast<std::size_t>(p)];
        return k >= n ? p : first_copy[static_cast<std::size_t>(p)] + k;
    };
    // Faces that wrap: not extruded, on a wrapping patch, with a layered point.
    std::vector<char> wraps(static_cast<std::size_t>(mesh.n_faces()), 0);
    std::vector<label> wrapped;
    auto layered = [&](label p) { return x.point_layers[static_cast<std::size_t>(p)] > 0; };
    for (std::size_t p = 0; p < x.wrap_patches.size() && p < mesh.patches().size(); ++p) {
        if (!x.wrap_patches[p]) continue;
        const Patch& patch = mesh.patches()[p];
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            if (face_layers[static_cast<std::size_t>(f)] > 0) continue;
            const auto pts = mesh.face(f);
            if (std::any_of(pts.begin(), pts.end(), layered)) {
                wraps[static_cast<std::size_t>(f)] = 1;
                wrapped.push_back(f);
            }
        }
    }
    // The boundary faces on each edge of the extruded and wrapping faces.
    std::vector<label> edged;
    for (label f = mesh.n_internal_faces(); f < mesh.n_faces(); ++f) {
        if (face_layers[static_cast<std::size_t>(f)] > 0 || wraps[static_cast<std::size_t>(f)]) edged.push_back(f);
    }
    const auto edge_faces = boundary_faces_on_edges(mesh, edged);
    auto other_face = [&](label f, label a, label b) {
        const auto& across = edge_faces.at(edge_key(a, b));
        FROUDE_REQUIRE(across.size() == 2, "an edge of an extruded or wrapping face is shared by two boundary faces");
        return across[0] == f ? across[1] : across[0];
    };
    // Edges between two wrapping faces with a layered end: the mesh faces along them take the
    // layered points' columns.
    std::unordered_map<std::uint64_t, char> column_edges;
    for (const label f : wrapped) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const label a = pts[i], b = pts[(i + 1) % pts.size()];
            if (!layered(a) && !layered(b)) continue;
            const label g = other_face(f, a, b);
            if (face_layers[static_cast<std::size_t>(g)] > 0) continue;  // the stack's side faces close the cell
            FROUDE_REQUIRE(wraps[static_cast<std::size_t>(g)], "a wrapping face meets only extruded or wrapping faces at a layered point");
            column_edges.emplace(edge_key(a, b), 1);
        }
    }
    MeshAssembly out;
    std::vector<label> pts;
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const label own = mesh.owner()[static_cast<std::size_t>(f)];
        if (face_layers[static_cast<std::size_t>(f)] > 0) continue;
        const bool internal = f < mesh.n_internal_faces();
        const auto face = mesh.face(f);
        if (wraps[static_cast<std::size_t>(f)]) {
            pts.clear();
            for (const label p : face) pts.push_back(level(p, 0));
            out.add_face(pts, own, -1, boundary_patch(mesh, f), f);
            continue;
        }
        const bool touches = !column_edges.empty() && std::any_of(face.begin(), face.end(), layered);
        if (!touches) {
            out.add_face(face, own, internal ? mesh.neighbour()[static_cast<std::size_t>(f)] : -1, internal ? -1 : boundary_patch(mesh, f), f);
            continue;
        }
        // Down the column of a, along the wall, up the column of b, for each column edge (a, b).
        pts.clear();
        for (std::size_t i = 0; i < face.size(); ++i) {
            const label a = face[i], b = face[(i + 1) % face.size()];
            pts.push_back(a);
            if (!column_edges.count(edge_key(a, b))) continue;
            for (int k = x.point_layers[static_cast<std::size_t>(a)] - 1; k >= 0; --k) pts.push_back(level(a, k));
            for (int k = 0; k < x.point_layers[static_cast<std::size_t>(b)]; ++k) pts.push_back(level(b, k));
        }
        out.add_face(pts, own, internal ? mesh.neighbour()[static_cast<std::size_t>(f)] : -1, internal ? -1 : boundary_patch(mesh, f), f);
    }
    LayeredMesh r;
    std::vector<label> cell_map(static_cast<std::size_t>(n_cells));
    r.layer_face.assign(static_cast<std::size_t>(n_cells), -1);
    r.layer.assign(static_cast<std::size_t>(n_cells), 0);
    for (label c = 0; c < mesh.n_cells(); ++c) cell_map[static_cast<std::size_t>(c)] = c;
    for (const label f : x.faces) {
        const int n = face_layers[static_cast<std::size_t>(f)];
        if (n == 0) continue;
        const auto face = mesh.face(f);
        const label own = mesh.owner()[static_cast<std::size_t>(f)];
        const label patch = boundary_patch(mesh, f);
        const label c1 = first_cell[static_cast<std::size_t>(f)];  // layer k is cell c1 + k - 1
        for (int k = 1; k <= n; ++k) {
            cell_map[static_cast<std::size_t>(c1 + k - 1)] = own;
            r.layer_face[static_cast<std::size_t>(c1 + k - 1)] = f;
            r.layer[static_cast<std::size_t>(c1 + k - 1)] = k;
        }
        // The old face now separates its cell from the top layer.
        out.add_face(face, own, c1 + n - 1, -1, -1);
        // The wall face (oriented as the old face: out of the domain).
        pts.clear();
        for (const label p : face) pts.push_back(level(p, 0));
        out.add_face(pts, c1, -1, patch, f);
        // Between layers k and k + 1, pointing away from the wall.
        for (int k = 1; k < n; ++k) {
            pts.clear();
            for (auto it = face.rbegin(); it != face.rend(); ++it) pts.push_back(level(*it, k));
            out.add_face(pts, c1 + k - 1, c1 + k, -1, -1);
        }
        // Side faces, edge by edge.
        for (std::size_t i = 0; i < face.size(); ++i) {
            const label a = face[i], b = face[(i + 1) % face.size()];
            if (x.point_layers[static_cast<std::size_t>(a)] == 0 && x.point_layers[static_cast<std::size_t>(b)] == 0) continue;  // no side faces
            const label g = other_face(f, a, b);
            const bool joins = face_layers[static_cast<std::size_t>(g)] > 0;
            if (joins && g < f) continue;  // added from g's side
            for (int k = 1; k <= n; ++k) {
                const label ring[4] = {level(a, k), level(b, k), level(b, k - 1), level(a, k - 1)};
                pts.clear();
                for (int j = 0; j < 4; ++j) {
                    if (pts.empty() || (ring[j] != pts.back() && (j < 3 || ring[j] != pts.front()))) pts.push_back(ring[j]);
                }
                if (pts.size() < 3) continue;  // both ends stop below this layer
                if (joins) {
                    FROUDE_REQUIRE(face_layers[static_cast<std::size_t>(g)] >= k, "the neighbouring stack reaches this layer");
                    out.add_face(pts, c1 + k - 1, first_cell[static_cast<std::size_t>(g)] + k - 1, -1, -1);
                } else if (wraps[static_cast<std::size_t>(g)]) {
                    out.add_face(pts, c1 + k - 1, mesh.owner()[static_cast<std::size_t>(g)], -1, -1);  // the wrapping cell
                } else {
                    out.add_face(pts, c1 + k - 1, -1, boundary_patch(mesh, g), -1);
                }
            }
        }
    }
    MeshAssembly::Result m = out.assemble(mesh, std::move(points), cell_map);
    r.mesh = std::move(m.mesh);
    r.face_map = std::move(m.face_map);
    r.cell_map = std::move(cell_map);
    r.wrapped = std::move(wrapped);
    return r;
}

}  // namespace froude
