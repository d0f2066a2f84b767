#include "froude/core/mesh/patch_face_merge.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "froude/core/mesh/mesh_assembly.hpp"

namespace froude {

namespace {

/// The mesh with some faces' point lists replaced and some faces dropped; points no face uses
/// any more are removed (labels compacted, point zones follow).
PolyMesh rebuild(const PolyMesh& mesh, const std::unordered_map<label, std::vector<label>>& replace, const std::vector<char>& drop) {
    auto points_of = [&](label f) -> std::span<const label> {
        const auto it = replace.find(f);
        return it == replace.end() ? mesh.face(f) : std::span<const label>(it->second);
    };
    std::vector<label> new_label(static_cast<std::size_t>(mesh.n_points()), -1);
    for (label f = 0; f < mesh.n_faces(); ++f) {
        if (drop[static_cast<std::size_t>(f)]) continue;
        for (const label p : points_of(f)) new_label[static_cast<std::size_t>(p)] = 0;
    }
    std::vector<Vec3> points;
    for (std::size_t p = 0; p < new_label.size(); ++p) {
        if (new_label[p] < 0) continue;
        new_label[p] = static_cast<label>(points.size());
        points.push_back(mesh.points()[p]);
    }
    MeshAssembly out;
    std::vector<label> pts;
    for (label f = 0; f < mesh.n_faces(); ++f) {
        if (drop[static_cast<std::size_t>(f)]) continue;
        pts.clear();
        for (const label p : points_of(f)) pts.push_back(new_label[static_cast<std::size_t>(p)]);
        const bool internal = f < mesh.n_internal_faces();
        out.add_face(pts, mesh.owner()[static_cast<std::size_t>(f)], internal ? mesh.neighbour()[static_cast<std::size_t>(f)] : -1, internal ? -1 : boundary_patch(mesh, f), f);
    }
    std::vector<label> cell_map(static_cast<std::size_t>(mesh.n_cells()));
    std::iota(cell_map.begin(), cell_map.end(), label{0});
    PolyMesh r = out.assemble(mesh, std::move(points), cell_map).mesh;
    for (Zone& z : r.point_zones()) {
        std::vector<label> kept;
        for (const label p : z.items) {
            if (new_label[static_cast<std::size_t>(p)] >= 0) kept.push_back(new_label[static_cast<std::size_t>(p)]);
        }
        z.items = std::move(kept);
    }
    return r;
}

/// The cells on either side of a face of `m` failing `limits`, one flag per cell.
std::vector<char> cells_in_error(const PolyMesh& m, const MotionQualityLimits& limits) {
    std::vector<char> bad(static_cast<std::size_t>(m.n_cells()), 0);
    for (const label f : faces_in_error(m, limits).faces) {
        bad[static_cast<std::size_t>(m.owner()[static_cast<std::size_t>(f)])] = 1;
        if (f < m.n_internal_faces()) bad[static_cast<std::size_t>(m.neighbour()[static_cast<std::size_t>(f)])] = 1;
    }
    return bad;
}

/// The cells of `after` with a failing face that were free of one before (`before`: cells_in_error
/// of the mesh `after` was made from, same cells).
std::vector<label> cells_with_new_errors(const std::vector<char>& before, const PolyMesh& after, const MotionQualityLimits& limits) {
    const std::vector<char> now = cells_in_error(after, limits);
    std::vector<label> cells;
    for (std::size_t c = 0; c < now.size(); ++c) {
        if (now[c] && !before[c]) cells.push_back(static_cast<label>(c));
    }
    return cells;
}

/// One loop through the outline of faces `group` (their edges used once), in their orientation;
/// empty if the outline is not a single loop.
std::vector<label> outline(const PolyMesh& mesh, const std::vector<label>& group) {
    std::vector<std::pair<label, label>> edges;
    for (const label f : group) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) edges.emplace_back(pts[i], pts[(i + 1) % pts.size()]);
    }
    std::vector<std::pair<label, label>> sorted(edges);
    std::sort(sorted.begin(), sorted.end());
    std::unordered_map<label, label> next;
    label count = 0;
    for (const auto& [a, b] : edges) {
        if (std::binary_search(sorted.begin(), sorted.end(), std::pair<label, label>{b, a})) continue;  // inside the group
        if (!next.emplace(a, b).second) return {};  // the outline touches itself
        ++count;
    }
    if (count < 3) return {};
    std::vector<label> loop{next.begin()->first};
    while (true) {
        const auto it = next.find(loop.back());
        if (it == next.end()) return {};
        if (it->second == loop.front()) break;
        loop.push_back(it->second);
        if (static_cast<label>(loop.size()) > count) return {};
    }
    return static_cast<label>(loop.size()) == count ? loop : std::vector<label>{};
}

/// Whether `loop` is nowhere concave by more than the angle of `concave_cos` about normal n.
bool concave_ok(std::span<const Vec3> P, const std::vector<label>& loop, const Vec3& n, scalar concave_cos) {
    const std::size_t m = loop.size();
    for (std::size_t i = 0; i < m; ++i) {
        const Vec3 a = P[static_cast<std::size_t>(loop[(i + m - 1) % m])], b = P[static_cast<std::size_t>(loop[i])], c = P[static_cast<std::size_t>(loop[(i + 1) % m])];
        const Vec3 e1 = b - a, e2 = c - b;
        const scalar l1 = mag(e1), l2 = mag(e2);
        if (l1 == 0 || l2 == 0) return false;
        if (dot(cross(e1, e2), n) < 0 && dot(e1, e2) / (l1 * l2) < concave_cos) return false;
    }
    return true;
}

}  // namespace

PolyMesh merge_patch_faces(const PolyMesh& mesh, const std::vector<char>& patches, scalar feature_cos, scalar concave_cos,
                           const MotionQualityLimits& limits, PatchFaceMergeReport& report) {
    // Candidate groups: per cell and patch, faces joined through shared edges at small angles.
    std::unordered_map<label, std::vector<label>> cell_faces;
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        if (!patches[p]) continue;
        const Patch& patch = mesh.patches()[p];
        for (label f = patch.start; f < patch.start + patch.size; ++f) cell_faces[mesh.owner()[static_cast<std::size_t>(f)]].push_back(f);
    }
    struct Group {
        label cell;
        std::vector<label> faces;
        std::vector<label> loop;
    };
    std::vector<Group> groups;
    auto normal = [&](label f) { return mesh.face_areas()[static_cast<std::size_t>(f)] / mesh.face_mag_areas()[static_cast<std::size_t>(f)]; };
    for (const auto& [cell, faces] : cell_faces) {
        if (faces.size() < 2) continue;
        // Union-find over the cell's faces on these patches.
        std::vector<std::size_t> root(faces.size());
        std::iota(root.begin(), root.end(), std::size_t{0});
        auto find = [&](std::size_t i) {
            while (root[i] != i) i = root[i] = root[root[i]];
            return i;
        };
        for (std::size_t i = 0; i < faces.size(); ++i) {
            for (std::size_t j = i + 1; j < faces.size(); ++j) {
                if (boundary_patch(mesh, faces[i]) != boundary_patch(mesh, faces[j]) || dot(normal(faces[i]), normal(faces[j])) < feature_cos) continue;
                const auto a = mesh.face(faces[i]), b = mesh.face(faces[j]);
                bool share = false;
                for (std::size_t k = 0; k < a.size() && !share; ++k) {
                    const label p = a[k], q = a[(k + 1) % a.size()];
                    for (std::size_t l = 0; l < b.size() && !share; ++l) share = b[l] == q && b[(l + 1) % b.size()] == p;
                }
                if (share) root[find(i)] = find(j);
            }
        }
        std::unordered_map<std::size_t, std::vector<label>> by_root;
        for (std::size_t i = 0; i < faces.size(); ++i) by_root[find(i)].push_back(faces[i]);
        for (auto& [r, g] : by_root) {
            if (g.size() < 2) continue;
            std::sort(g.begin(), g.end());
            std::vector<label> loop = outline(mesh, g);
            if (loop.empty()) continue;
            Vec3 n{};
            for (const label f : g) n += mesh.face_areas()[static_cast<std::size_t>(f)];
            if (!concave_ok(mesh.points(), loop, n / mag(n), concave_cos)) continue;
            groups.push_back({cell, std::move(g), std::move(loop)});
        }
    }
    std::sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) { return a.faces.front() < b.faces.front(); });
    // Merge, then undo the groups of cells that fail the quality limits (a few rounds).
    std::vector<char> use(groups.size(), 1);
    const std::vector<char> bad_before = cells_in_error(mesh, limits);
    for (int round = 0;; ++round) {
        std::unordered_map<label, std::vector<label>> replace;
        std::vector<char> drop(static_cast<std::size_t>(mesh.n_faces()), 0);
        for (std::size_t g = 0; g < groups.size(); ++g) {
            if (!use[g]) continue;
            replace[groups[g].faces.front()] = groups[g].loop;
            for (std::size_t k = 1; k < groups[g].faces.size(); ++k) drop[static_cast<std::size_t>(groups[g].faces[k])] = 1;
        }
        PolyMesh merged = rebuild(mesh, replace, drop);
        const std::vector<label> bad = round < 3 ? cells_with_new_errors(bad_before, merged, limits) : std::vector<label>{};
        label undone = 0;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            if (use[g] && std::binary_search(bad.begin(), bad.end(), groups[g].cell)) use[g] = 0, ++undone;
        }
        report.undone += undone;
        if (undone == 0) {
            for (std::size_t g = 0; g < groups.size(); ++g) {
                if (!use[g]) continue;
                ++report.merged_sets;
                report.faces_removed += static_cast<label>(groups[g].faces.size()) - 1;
            }
            report.points_removed += mesh.n_points() - merged.n_points();
            return merged;
        }
    }
}

PolyMesh remove_straight_edge_points(const PolyMesh& mesh, scalar min_cos, const MotionQualityLimits& limits, PatchFaceMergeReport& report) {
    const auto edges = mesh_edges(mesh);
    const std::size_t np = static_cast<std::size_t>(mesh.n_points());
    std::vector<int> degree(np, 0);
    std::vector<std::array<label, 2>> ends(np, {-1, -1});
    for (const auto& [a, b] : edges) {
        for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
            const std::size_t i = static_cast<std::size_t>(p);
            if (degree[i] < 2) ends[i][static_cast<std::size_t>(degree[i])] = q;
            ++degree[i];
        }
    }
    const auto P = mesh.points();
    std::vector<char> candidate(np, 0);
    for (std::size_t p = 0; p < np; ++p) {
        if (degree[p] != 2) continue;
        const Vec3 e1 = P[p] - P[static_cast<std::size_t>(ends[p][0])], e2 = P[static_cast<std::size_t>(ends[p][1])] - P[p];
        candidate[p] = dot(e1, e2) > min_cos * mag(e1) * mag(e2) ? 1 : 0;
    }
    // Never a face below a triangle: such a face keeps its points.
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const auto pts = mesh.face(f);
        const auto left = std::count_if(pts.begin(), pts.end(), [&](label p) { return !candidate[static_cast<std::size_t>(p)]; });
        if (left < 3) {
            for (const label p : pts) candidate[static_cast<std::size_t>(p)] = 0;
        }
    }
    const std::vector<char> bad_before = cells_in_error(mesh, limits);
    for (int round = 0;; ++round) {
        std::unordered_map<label, std::vector<label>> replace;
        for (label f = 0; f < mesh.n_faces(); ++f) {
            const auto pts = mesh.face(f);
            if (std::none_of(pts.begin(), pts.end(), [&](label p) { return candidate[static_cast<std::size_t>(p)]; })) continue;
            std::vector<label> kept;
            for (const label p : pts) {
                if (!candidate[static_cast<std::size_t>(p)]) kept.push_back(p);
            }
            replace[f] = std::move(kept);
        }
        PolyMesh r = rebuild(mesh, replace, std::vector<char>(static_cast<std::size_t>(mesh.n_faces()), 0));
        const std::vector<label> bad = round < 3 ? cells_with_new_errors(bad_before, r, limits) : std::vector<label>{};
        if (bad.empty()) {
            report.points_removed += mesh.n_points() - r.n_points();
            return r;
        }
        const auto cfo = mesh.cell_face_offsets();
        const auto cfl = mesh.cell_face_labels();
        for (const label c : bad) {
            for (label k = cfo[static_cast<std::size_t>(c)]; k < cfo[static_cast<std::size_t>(c) + 1]; ++k) {
                for (const label p : mesh.face(cfl[static_cast<std::size_t>(k)])) {
                    if (candidate[static_cast<std::size_t>(p)]) candidate[static_cast<std::size_t>(p)] = 0, ++report.undone;
                }
            }
        }
    }
}

}  // namespace froude
