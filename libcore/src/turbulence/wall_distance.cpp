#include "froude/core/turbulence/wall_distance.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "froude/core/mesh/triangle_distance.hpp"

namespace froude {

bool is_wall_patch(const Patch& p) {
    return p.type == "wall" || std::find(p.in_groups.begin(), p.in_groups.end(), "wall") != p.in_groups.end();
}

std::vector<scalar> wall_distance(const PolyMesh& mesh, const Communicator& comm) {
    // This process's wall triangles, flattened (9 numbers each).
    std::vector<scalar> mine;
    const auto points = mesh.points();
    const auto Cf = mesh.face_centres();
    for (const Patch& p : mesh.patches()) {
        if (!is_wall_patch(p)) continue;
        for (label f = p.start; f < p.start + p.size; ++f) {
            const auto face = mesh.face(f);
            const Vec3& c = Cf[static_cast<std::size_t>(f)];
            for (std::size_t i = 0; i < face.size(); ++i) {
                const Vec3& a = points[static_cast<std::size_t>(face[i])];
                const Vec3& b = points[static_cast<std::size_t>(face[(i + 1) % face.size()])];
                for (const Vec3* v : {&a, &b, &c}) mine.insert(mine.end(), v->c.begin(), v->c.end());
            }
        }
    }
    // Every process needs every wall: gathered by a sum over disjoint slots.
    std::vector<scalar> all = mine;
    if (comm.parallel()) {
        std::vector<scalar> counts(static_cast<std::size_t>(comm.size()), 0.0);
        counts[static_cast<std::size_t>(comm.rank())] = static_cast<scalar>(mine.size());
        comm.sum(counts);
        std::size_t offset = 0, total = 0;
        for (int r = 0; r < comm.size(); ++r) {
            if (r < comm.rank()) offset += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
            total += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
        }
        all.assign(total, 0.0);
        std::copy(mine.begin(), mine.end(), all.begin() + static_cast<std::ptrdiff_t>(offset));
        comm.sum(all);
    }
    std::vector<std::array<Vec3, 3>> triangles(all.size() / 9);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (std::size_t v = 0; v < 3; ++v) triangles[t][v] = Vec3(all[9 * t + 3 * v], all[9 * t + 3 * v + 1], all[9 * t + 3 * v + 2]);
    }
    return TriangleDistance(triangles).distances(mesh.cell_centres());
}

std::vector<scalar> near_wall_distance(const PolyMesh& mesh) {
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    const auto Cf = mesh.face_centres();
    const auto Sf = mesh.face_areas();
    const auto C = mesh.cell_centres();
    const auto own = mesh.owner();
    const auto points = mesh.points();
    std::vector<scalar> y(static_cast<std::size_t>(mesh.n_faces()) - n_int);
    for (std::size_t f = n_int; f < static_cast<std::size_t>(mesh.n_faces()); ++f) {
        const Vec3 n = Sf[f] / mesh.face_mag_areas()[f];
        y[f - n_int] = std::abs(dot(n, Cf[f] - C[static_cast<std::size_t>(own[f])]));
    }
    std::vector<Vec3> poly;
    for (const Patch& p : mesh.patches()) {
        if (!is_wall_patch(p)) continue;
        // The patch's faces around each point.
        std::unordered_map<label, std::vector<label>> point_faces;
        for (label f = p.start; f < p.start + p.size; ++f) {
            for (const label pt : mesh.face(f)) point_faces[pt].push_back(f);
        }
        std::vector<label> nbrs;
        for (label f = p.start; f < p.start + p.size; ++f) {
            nbrs.clear();
            for (const label pt : mesh.face(f)) nbrs.insert(nbrs.end(), point_faces[pt].begin(), point_faces[pt].end());
            std::sort(nbrs.begin(), nbrs.end());
            nbrs.erase(std::unique(nbrs.begin(), nbrs.end()), nbrs.end());
            const Vec3& c = C[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])];
            scalar d = std::numeric_limits<scalar>::infinity();
            for (const label g : nbrs) {
                poly.clear();
                for (const label pt : mesh.face(g)) poly.push_back(points[static_cast<std::size_t>(pt)]);
                d = std::min(d, point_face_distance(c, poly));
            }
            y[static_cast<std::size_t>(f) - n_int] = d;
        }
    }
    return y;
}

}  // namespace froude
