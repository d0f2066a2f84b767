#include "froude/core/mesh/mesh_assembly.hpp"

#include <algorithm>
#include <numeric>

#include "froude/core/util/error.hpp"

namespace froude {

label boundary_patch(const PolyMesh& mesh, label f) {
    const auto& patches = mesh.patches();
    for (std::size_t p = 0; p < patches.size(); ++p) {
        if (f >= patches[p].start && f < patches[p].start + patches[p].size) return static_cast<label>(p);
    }
    FROUDE_REQUIRE(false, "every boundary face belongs to a patch");
    return -1;
}

void MeshAssembly::add_face(std::span<const label> points, label owner, label neighbour, label patch, label origin) {
    FROUDE_REQUIRE(neighbour >= 0 || patch >= 0, "a boundary face has a patch");
    faces_.push_back({owner, neighbour, patch, origin, static_cast<label>(points_.size()), static_cast<label>(points.size())});
    points_.insert(points_.end(), points.begin(), points.end());
}

MeshAssembly::Result MeshAssembly::assemble(const PolyMesh& old, std::vector<Vec3> points, std::span<const label> cell_map) {
    for (Face& f : faces_) {
        if (f.neighbour >= 0 && f.owner > f.neighbour) {
            std::swap(f.owner, f.neighbour);
            std::reverse(points_.begin() + f.start, points_.begin() + f.start + f.size);
        }
    }
    std::vector<std::size_t> order(faces_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        const Face& a = faces_[x];
        const Face& b = faces_[y];
        const bool ia = a.neighbour >= 0, ib = b.neighbour >= 0;
        if (ia != ib) return ia;
        if (ia) return a.owner != b.owner ? a.owner < b.owner : a.neighbour < b.neighbour;
        return a.patch < b.patch;
    });
    std::vector<label> offsets{0}, labels, owner, neighbour;
    Result r;
    std::vector<Patch> patches = old.patches();
    for (Patch& p : patches) p.size = 0;
    offsets.reserve(faces_.size() + 1);
    labels.reserve(points_.size());
    owner.reserve(faces_.size());
    r.face_map.reserve(faces_.size());
    for (const std::size_t i : order) {
        const Face& f = faces_[i];
        labels.insert(labels.end(), points_.begin() + f.start, points_.begin() + f.start + f.size);
        offsets.push_back(static_cast<label>(labels.size()));
        owner.push_back(f.owner);
        if (f.neighbour >= 0) neighbour.push_back(f.neighbour);
        else ++patches[static_cast<std::size_t>(f.patch)].size;
        r.face_map.push_back(f.origin);
    }
    label start = static_cast<label>(neighbour.size());
    for (Patch& p : patches) {
        p.start = start;
        start += p.size;
    }
    r.mesh = PolyMesh(std::move(points), std::move(offsets), std::move(labels), std::move(owner), std::move(neighbour), std::move(patches));
    // Zones follow: a cell's parts (or the cells made beside it) are in its zones, a face's parts in its zone.
    for (const Zone& z : old.cell_zones()) {
        std::vector<char> in(static_cast<std::size_t>(old.n_cells()), 0);
        for (const label c : z.items) in[static_cast<std::size_t>(c)] = 1;
        Zone nz{z.name, {}, {}};
        for (std::size_t c = 0; c < cell_map.size(); ++c) {
            if (cell_map[c] >= 0 && in[static_cast<std::size_t>(cell_map[c])]) nz.items.push_back(static_cast<label>(c));
        }
        r.mesh.cell_zones().push_back(std::move(nz));
    }
    for (const Zone& z : old.face_zones()) {
        std::vector<signed char> flip(static_cast<std::size_t>(old.n_faces()), -1);
        for (std::size_t i = 0; i < z.items.size(); ++i) flip[static_cast<std::size_t>(z.items[i])] = i < z.flip_map.size() ? z.flip_map[i] : 0;
        Zone nz{z.name, {}, {}};
        for (std::size_t f = 0; f < r.face_map.size(); ++f) {
            const label o = r.face_map[f];
            if (o < 0 || flip[static_cast<std::size_t>(o)] < 0) continue;
            nz.items.push_back(static_cast<label>(f));
            nz.flip_map.push_back(flip[static_cast<std::size_t>(o)]);
        }
        r.mesh.face_zones().push_back(std::move(nz));
    }
    r.mesh.point_zones() = old.point_zones();
    faces_.clear();
    points_.clear();
    return r;
}

}  // namespace froude
