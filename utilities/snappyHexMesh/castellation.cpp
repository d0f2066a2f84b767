#include "castellation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_map>

#include "froude/core/mesh/mesh_subset.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude::snappy {

namespace {

/// The cell holding `x`: the nearest cell centre whose cell has x behind all its faces; -1 if none.
label find_cell(const PolyMesh& mesh, const Vec3& x) {
    const auto C = mesh.cell_centres();
    const auto offs = mesh.cell_face_offsets();
    const auto cf = mesh.cell_face_labels();
    std::vector<std::pair<scalar, label>> by_distance;
    by_distance.reserve(C.size());
    for (std::size_t c = 0; c < C.size(); ++c) by_distance.emplace_back(dot(C[c] - x, C[c] - x), static_cast<label>(c));
    const std::size_t n = std::min<std::size_t>(by_distance.size(), 64);
    std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(n), by_distance.end());
    for (std::size_t i = 0; i < n; ++i) {
        const label c = by_distance[i].second;
        bool inside = true;
        for (label k = offs[static_cast<std::size_t>(c)]; k < offs[static_cast<std::size_t>(c) + 1] && inside; ++k) {
            const label f = cf[static_cast<std::size_t>(k)];
            const scalar sign = mesh.owner()[static_cast<std::size_t>(f)] == c ? 1 : -1;
            inside = sign * dot(mesh.face_areas()[static_cast<std::size_t>(f)], x - mesh.face_centres()[static_cast<std::size_t>(f)]) <= 0;
        }
        if (inside) return c;
    }
    return -1;
}

/// Cells reached from `start` through internal faces that are not blocked.
std::vector<char> flood(const PolyMesh& mesh, label start, const std::vector<label>& blocked) {
    std::vector<char> reached(static_cast<std::size_t>(mesh.n_cells()), 0);
    const auto offs = mesh.cell_face_offsets();
    const auto cf = mesh.cell_face_labels();
    std::deque<label> queue{start};
    reached[static_cast<std::size_t>(start)] = 1;
    while (!queue.empty()) {
        const label c = queue.front();
        queue.pop_front();
        for (label k = offs[static_cast<std::size_t>(c)]; k < offs[static_cast<std::size_t>(c) + 1]; ++k) {
            const label f = cf[static_cast<std::size_t>(k)];
            if (f >= mesh.n_internal_faces() || blocked[static_cast<std::size_t>(f)] >= 0) continue;
            const label o = mesh.owner()[static_cast<std::size_t>(f)], n = mesh.neighbour()[static_cast<std::size_t>(f)];
            const label other = o == c ? n : o;
            if (!reached[static_cast<std::size_t>(other)]) {
                reached[static_cast<std::size_t>(other)] = 1;
                queue.push_back(other);
            }
        }
    }
    return reached;
}

}  // namespace

PolyMesh castellate(const PolyMesh& mesh, const Settings& s, std::ostream& log, CastellationReport& report) {
    // The new patches: the mesh's, then one per region of every meshed surface.
    std::vector<Patch> patches = mesh.patches();
    std::vector<std::vector<label>> region_patch(s.surfaces.size());
    for (std::size_t i = 0; i < s.surfaces.size(); ++i) {
        for (std::size_t r = 0; r < s.surfaces[i].patch_names.size(); ++r) {
            const std::string& name = s.surfaces[i].patch_names[r];
            label p = mesh.find_patch(name);
            if (p < 0) {
                Patch np;
                np.name = name;
                np.type = s.surfaces[i].patch_types[r];
                if (np.type == "wall") np.in_groups = {"wall"};
                p = static_cast<label>(patches.size());
                patches.push_back(std::move(np));
            }
            region_patch[i].push_back(p);
        }
    }

    // 1. Faces whose segment (cell centre to cell centre, or to the face centre) crosses a surface.
    const auto C = mesh.cell_centres();
    const auto Cf = mesh.face_centres();
    std::vector<label> blocked(static_cast<std::size_t>(mesh.n_faces()), -1);
    std::vector<std::pair<Vec3, Vec3>> boxes;
    for (const MeshedSurface& m : s.surfaces) boxes.push_back(m.surface->bounds());
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const Vec3 a = C[static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)])];
        const Vec3 b = f < mesh.n_internal_faces() ? C[static_cast<std::size_t>(mesh.neighbour()[static_cast<std::size_t>(f)])] : Cf[static_cast<std::size_t>(f)];
        scalar best = std::numeric_limits<scalar>::max();
        for (std::size_t i = 0; i < s.surfaces.size(); ++i) {
            const auto& [lo, hi] = boxes[i];
            bool overlap = true;
            for (int k = 0; k < 3; ++k) overlap = overlap && std::max(a[k], b[k]) >= lo[k] && std::min(a[k], b[k]) <= hi[k];
            if (!overlap) continue;
            const auto hit = s.surfaces[i].surface->first_hit(a, b);
            if (hit && hit->t < best) {
                best = hit->t;
                blocked[static_cast<std::size_t>(f)] = region_patch[i][static_cast<std::size_t>(hit->region)];
            }
        }
        report.intersected_faces += blocked[static_cast<std::size_t>(f)] >= 0 ? 1 : 0;
    }
    log << "Surface intersection: " << report.intersected_faces << " faces crossed by the surfaces\n";

    // 2. The cells reached from locationInMesh.
    const label start = find_cell(mesh, s.location_in_mesh);
    if (start < 0) s.location_entry->fail("locationInMesh " + froude::format_vector(s.location_in_mesh) + " is not inside the mesh", "a point inside the background mesh, in the fluid");
    for (const MeshedSurface& m : s.surfaces) {
        const auto& [lo, hi] = m.surface->bounds();
        bool in_box = true;
        for (int k = 0; k < 3; ++k) in_box = in_box && s.location_in_mesh[k] >= lo[k] && s.location_in_mesh[k] <= hi[k];
        if (in_box && m.surface->side(s.location_in_mesh) == Side::inside) {
            s.location_entry->fail("locationInMesh " + froude::format_vector(s.location_in_mesh) + " is inside the surface " + m.surface->name(), "a point in the fluid, outside every body");
        }
    }
    log << "Removing mesh beyond surface intersections\nKeeping all cells containing inside points\n";
    std::vector<char> keep = flood(mesh, start, blocked);
    report.reached_cells = static_cast<label>(std::count(keep.begin(), keep.end(), 1));
    log << "Selected for keeping : " << report.reached_cells << " cells.\n\n";

    // 3. Problem cells: those snapping would flatten. Boundary = the surfaces' faces of the kept
    //    region (exposed or baffle); a cell with all its points on it is removed, and so are the
    //    cells with all but one point on it when four or more of them share that point; then each
    //    internal face with all its edges on the boundary is blocked. Removing a cell makes its faces
    //    boundary for the cells after it (OpenFOAM's order).
    log << "Introducing baffles to block off problem cells\n";
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    std::vector<char> bpoint(static_cast<std::size_t>(mesh.n_points()), 0);
    std::unordered_map<std::uint64_t, char> bedge;
    std::vector<char> bface(static_cast<std::size_t>(mesh.n_faces()), 0);
    auto mark_face = [&](label f) {
        bface[static_cast<std::size_t>(f)] = 1;
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            bpoint[static_cast<std::size_t>(pts[i])] = 1;
            bedge[edge_key(pts[i], pts[(i + 1) % pts.size()])] = 1;
        }
    };
    for (label f = 0; f < mesh.n_faces(); ++f) {
        if (blocked[static_cast<std::size_t>(f)] < 0) continue;
        const bool o = keep[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] != 0;
        const bool n = f < mesh.n_internal_faces() && keep[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])] != 0;
        if (o || n) mark_face(f);
    }
    // The patch a problem cell's faces get: the surface patch nearest (by the surfaces' nearest point).
    auto nearest_patch = [&](label f) {
        scalar best = std::numeric_limits<scalar>::max();
        label p = region_patch[0][0];
        for (std::size_t i = 0; i < s.surfaces.size(); ++i) {
            const SurfaceHit h = s.surfaces[i].surface->nearest(Cf[static_cast<std::size_t>(f)]);
            if (h.t < best) {
                best = h.t;
                p = region_patch[i][static_cast<std::size_t>(h.region)];
            }
        }
        return p;
    };
    const auto offs = mesh.cell_face_offsets();
    const auto cf = mesh.cell_face_labels();
    std::vector<label> cell_points;
    auto points_of = [&](label c) {
        cell_points.clear();
        for (label k = offs[static_cast<std::size_t>(c)]; k < offs[static_cast<std::size_t>(c) + 1]; ++k) {
            for (const label p : mesh.face(cf[static_cast<std::size_t>(k)])) cell_points.push_back(p);
        }
        std::sort(cell_points.begin(), cell_points.end());
        cell_points.erase(std::unique(cell_points.begin(), cell_points.end()), cell_points.end());
    };
    auto block_cell = [&](label c) {
        for (label k = offs[static_cast<std::size_t>(c)]; k < offs[static_cast<std::size_t>(c) + 1]; ++k) {
            const label f = cf[static_cast<std::size_t>(k)];
            if (f < mesh.n_internal_faces() && blocked[static_cast<std::size_t>(f)] < 0) {
                blocked[static_cast<std::size_t>(f)] = nearest_patch(f);
                mark_face(f);
            }
        }
    };
    std::vector<char> seven(static_cast<std::size_t>(mesh.n_cells()), 0);
    std::vector<label> seven_anchor;
    for (label c = 0; c < mesh.n_cells(); ++c) {
        if (!keep[static_cast<std::size_t>(c)]) continue;
        points_of(c);
        label on = 0, off_point = -1;
        for (const label p : cell_points) {
            if (bpoint[static_cast<std::size_t>(p)]) ++on;
            else off_point = p;
        }
        // Every point counts as an anchor (a background mesh without refinement levels, as
        // OpenFOAM's hexRef8 takes a mesh it did not refine).
        if (on == 8) {
            block_cell(c);
            ++report.problem_cells;
        } else if (on == 7) {
            seven[static_cast<std::size_t>(c)] = 1;
            seven_anchor.push_back(off_point);
        }
    }
    // Points shared by more than three seven-point cells: those cells go.
    std::sort(seven_anchor.begin(), seven_anchor.end());
    seven_anchor.erase(std::unique(seven_anchor.begin(), seven_anchor.end()), seven_anchor.end());
    if (!seven_anchor.empty()) {
        std::vector<char> is_anchor(static_cast<std::size_t>(mesh.n_points()), 0);
        for (const label p : seven_anchor) is_anchor[static_cast<std::size_t>(p)] = 1;
        std::unordered_map<label, std::vector<label>> cells_at;
        for (label c = 0; c < mesh.n_cells(); ++c) {
            if (!seven[static_cast<std::size_t>(c)]) continue;
            points_of(c);
            for (const label p : cell_points) {
                if (is_anchor[static_cast<std::size_t>(p)]) cells_at[p].push_back(c);
            }
        }
        for (const label p : seven_anchor) {
            const auto& cells = cells_at[p];
            if (cells.size() <= 3) continue;
            for (const label c : cells) {
                if (!seven[static_cast<std::size_t>(c)]) continue;
                seven[static_cast<std::size_t>(c)] = 0;
                block_cell(c);
                ++report.problem_cells;
            }
        }
    }
    // Internal faces with every edge on the boundary (boundary not grown by these).
    label all_edge_faces = 0;
    for (label f = 0; f < mesh.n_internal_faces(); ++f) {
        if (blocked[static_cast<std::size_t>(f)] >= 0) continue;
        const auto pts = mesh.face(f);
        bool all = true;
        for (std::size_t i = 0; i < pts.size() && all; ++i) all = bedge.count(edge_key(pts[i], pts[(i + 1) % pts.size()])) > 0;
        if (all) {
            blocked[static_cast<std::size_t>(f)] = nearest_patch(f);
            ++all_edge_faces;
        }
    }
    log << "Problem cells: " << report.problem_cells << " cells blocked off (all points, or seven of eight round a shared point, on the surface); "
        << all_edge_faces << " faces with every edge on the surface\n";
    keep = flood(mesh, start, blocked);

    // 4. Baffles: blocked faces with both cells kept. Free-standing ones (an edge used by the two
    //    baffle faces and no other boundary face) whose cell-to-cell segment crosses the surfaces at
    //    two distinct points with normals within planarAngle are merged back, as OpenFOAM does.
    auto is_baffle = [&](label f) {
        return f < mesh.n_internal_faces() && blocked[static_cast<std::size_t>(f)] >= 0 && keep[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] &&
               keep[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])];
    };
    std::unordered_map<std::uint64_t, label> edge_count;
    constexpr label kBaffle = 1000000;
    auto count_edges = [&](label f, label add) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) edge_count[edge_key(pts[i], pts[(i + 1) % pts.size()])] += add;
    };
    for (const Patch& p : mesh.patches()) {
        if (p.is_coupled()) continue;  // boundary faces of kept cells on uncoupled patches count
        for (label f = p.start; f < p.start + p.size; ++f) {
            if (keep[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])]) count_edges(f, 1);
        }
    }
    for (label f = 0; f < mesh.n_internal_faces(); ++f) {
        const bool o = keep[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] != 0;
        if (blocked[static_cast<std::size_t>(f)] < 0) continue;
        const bool n = keep[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])] != 0;
        if (o && n) count_edges(f, 2 * (kBaffle + 1));
        else if (o || n) count_edges(f, 1);
    }
    scalar box = 0;
    {
        Vec3 lo = mesh.points()[0], hi = lo;
        for (const Vec3& x : mesh.points()) {
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], x[k]);
                hi[k] = std::max(hi[k], x[k]);
            }
        }
        box = mag(hi - lo);
    }
    const scalar merge_distance = s.merge_tolerance * box;
    const scalar planar_cos = std::cos(s.planar_angle * 3.14159265358979323846 / 180.0);
    label free_standing = 0, merged = 0;
    for (label f = 0; f < mesh.n_internal_faces(); ++f) {
        if (!is_baffle(f)) continue;
        ++report.baffles;
        const auto pts = mesh.face(f);
        bool edge_of_region = false;
        for (std::size_t i = 0; i < pts.size() && !edge_of_region; ++i) {
            edge_of_region = edge_count[edge_key(pts[i], pts[(i + 1) % pts.size()])] == 2 * kBaffle + 2;
        }
        if (!edge_of_region) continue;
        ++free_standing;
        Vec3 a = C[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])], b = C[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])];
        const Vec3 extend = 1.5e-8 * (b - a);  // OpenFOAM's ROOTSMALL
        a = a - extend;
        b = b + extend;
        std::vector<SurfaceHit> hits;
        for (const MeshedSurface& m : s.surfaces) {
            for (const SurfaceHit& h : m.surface->all_hits(a, b)) hits.push_back(h);
        }
        if (hits.size() < 2) continue;
        const auto [first, last] = std::minmax_element(hits.begin(), hits.end(), [](const SurfaceHit& p, const SurfaceHit& q) { return p.t < q.t; });
        if (mag(first->point - last->point) > merge_distance && dot(first->normal, last->normal) > planar_cos) {
            blocked[static_cast<std::size_t>(f)] = -1;
            ++merged;
        }
    }
    report.baffles -= merged;
    log << "Free-standing baffles: " << free_standing << " of " << report.baffles + merged << "; " << merged << " planar (normals within "
        << s.planar_angle << " degrees) merged back into internal faces\n";
    // Boundary faces of kept cells keep their patch unless a surface crosses the segment from their
    // cell's centre to them: then they are the surface's (OpenFOAM repatches them).
    MeshSubset sub = subset_mesh(mesh, keep, blocked, std::move(patches));
    log << "After subsetting : cells:" << sub.mesh.n_cells() << "  faces:" << sub.mesh.n_faces() << "  points:" << sub.mesh.n_points() << "\n";
    if (report.baffles > 0) log << "Baffles left (a surface between two kept cells): " << report.baffles << ", as pairs of boundary faces\n";
    return std::move(sub.mesh);
}

}  // namespace froude::snappy
