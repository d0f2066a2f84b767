#include "froude/core/mesh/mesh_subset.hpp"

#include <algorithm>

#include "froude/core/util/error.hpp"

namespace froude {

MeshSubset subset_mesh(const PolyMesh& mesh, std::span<const char> keep, std::span<const label> face_patch, std::vector<Patch> patches) {
    FROUDE_REQUIRE(keep.size() == static_cast<std::size_t>(mesh.n_cells()), "a keep flag per cell");
    FROUDE_REQUIRE(face_patch.size() == static_cast<std::size_t>(mesh.n_faces()), "a patch (or -1) per face");
    FROUDE_REQUIRE(patches.size() >= mesh.patches().size(), "the new patch list starts with the mesh's patches");
    MeshSubset r;
    std::vector<label> new_cell(keep.size(), -1);
    for (std::size_t c = 0; c < keep.size(); ++c) {
        if (!keep[c]) continue;
        new_cell[c] = static_cast<label>(r.cell_map.size());
        r.cell_map.push_back(static_cast<label>(c));
    }
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    // Faces: (old face, new owner, new neighbour or -1, patch, reversed).
    struct F {
        label face, owner, neighbour, patch;
        bool reversed;
    };
    std::vector<F> internal;
    std::vector<std::vector<F>> boundary(patches.size());
    for (label f = 0; f < mesh.n_internal_faces(); ++f) {
        const label o = new_cell[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])];
        const label n = new_cell[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])];
        const label p = face_patch[static_cast<std::size_t>(f)];
        if (o < 0 && n < 0) continue;
        if (o >= 0 && n >= 0 && p < 0) {
            internal.push_back({f, o, n, -1, false});
            continue;
        }
        FROUDE_REQUIRE(p >= 0 && static_cast<std::size_t>(p) < patches.size(), "an exposed face has a patch");
        if (o >= 0) boundary[static_cast<std::size_t>(p)].push_back({f, o, -1, p, false});
        if (n >= 0) boundary[static_cast<std::size_t>(p)].push_back({f, n, -1, p, true});
    }
    // Each patch: its own faces first (those not moved), then the faces exposed or moved into it.
    std::vector<std::vector<F>> own_faces(patches.size()), moved(patches.size());
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            const label o = new_cell[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])];
            if (o < 0) continue;
            const label to = face_patch[static_cast<std::size_t>(f)];
            FROUDE_REQUIRE(to < static_cast<label>(patches.size()), "a moved face's patch exists");
            if (to >= 0 && to != static_cast<label>(p)) moved[static_cast<std::size_t>(to)].push_back({f, o, -1, to, false});
            else own_faces[p].push_back({f, o, -1, static_cast<label>(p), false});
        }
    }
    for (std::size_t p = 0; p < patches.size(); ++p) {
        boundary[p].insert(boundary[p].begin(), own_faces[p].begin(), own_faces[p].end());
        boundary[p].insert(boundary[p].end(), moved[p].begin(), moved[p].end());
    }
    std::vector<label> point_new(static_cast<std::size_t>(mesh.n_points()), -1);
    std::vector<label> offsets{0}, labels, owner, neighbour;
    auto add = [&](const F& f) {
        const auto pts = mesh.face(f.face);
        const std::size_t start = labels.size();
        for (const label p : pts) {
            label& q = point_new[static_cast<std::size_t>(p)];
            if (q < 0) {
                q = static_cast<label>(r.point_map.size());
                r.point_map.push_back(p);
            }
            labels.push_back(q);
        }
        if (f.reversed) std::reverse(labels.begin() + static_cast<std::ptrdiff_t>(start) + 1, labels.end());
        offsets.push_back(static_cast<label>(labels.size()));
        owner.push_back(f.owner);
        r.face_map.push_back(f.face);
    };
    for (const F& f : internal) {
        add(f);
        neighbour.push_back(f.neighbour);
    }
    for (std::size_t p = 0; p < patches.size(); ++p) {
        patches[p].start = static_cast<label>(owner.size());
        patches[p].size = static_cast<label>(boundary[p].size());
        for (const F& f : boundary[p]) add(f);
    }
    std::vector<Vec3> points;
    points.reserve(r.point_map.size());
    for (const label p : r.point_map) points.push_back(mesh.points()[static_cast<std::size_t>(p)]);
    // Point labels in the order of first use; renumber them by old label to keep the original order.
    std::vector<label> order(r.point_map.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<label>(i);
    std::sort(order.begin(), order.end(), [&](label a, label b) { return r.point_map[static_cast<std::size_t>(a)] < r.point_map[static_cast<std::size_t>(b)]; });
    std::vector<label> rank(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) rank[static_cast<std::size_t>(order[i])] = static_cast<label>(i);
    for (label& q : labels) q = rank[static_cast<std::size_t>(q)];
    std::vector<Vec3> sorted_points(points.size());
    std::vector<label> sorted_map(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        sorted_points[static_cast<std::size_t>(rank[i])] = points[i];
        sorted_map[static_cast<std::size_t>(rank[i])] = r.point_map[i];
    }
    r.point_map = std::move(sorted_map);
    r.mesh = PolyMesh(std::move(sorted_points), std::move(offsets), std::move(labels), std::move(owner), std::move(neighbour), std::move(patches));
    for (const Zone& z : mesh.cell_zones()) {
        Zone nz{z.name, {}, {}};
        for (const label c : z.items) {
            if (new_cell[static_cast<std::size_t>(c)] >= 0) nz.items.push_back(new_cell[static_cast<std::size_t>(c)]);
        }
        r.mesh.cell_zones().push_back(std::move(nz));
    }
    std::vector<label> first_new(static_cast<std::size_t>(mesh.n_faces()), -1);
    for (std::size_t f = 0; f < r.face_map.size(); ++f) {
        label& x = first_new[static_cast<std::size_t>(r.face_map[f])];
        if (x < 0) x = static_cast<label>(f);
    }
    for (const Zone& z : mesh.face_zones()) {
        Zone nz{z.name, {}, {}};
        for (std::size_t i = 0; i < z.items.size(); ++i) {
            const label f = first_new[static_cast<std::size_t>(z.items[i])];
            if (f < 0) continue;
            nz.items.push_back(f);
            nz.flip_map.push_back(i < z.flip_map.size() ? z.flip_map[i] : 0);
        }
        r.mesh.face_zones().push_back(std::move(nz));
    }
    for (const Zone& z : mesh.point_zones()) {
        Zone nz{z.name, {}, {}};
        for (const label p : z.items) {
            if (point_new[static_cast<std::size_t>(p)] >= 0) nz.items.push_back(rank[static_cast<std::size_t>(point_new[static_cast<std::size_t>(p)])]);
        }
        r.mesh.point_zones().push_back(std::move(nz));
    }
    return r;
}

}  // namespace froude
