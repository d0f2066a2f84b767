#include "layer_patch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

#include "froude/core/mesh/boundary_edge_faces.hpp"
#include "mesh_motion.hpp"

namespace froude::snappy {

scalar cos_deg(scalar degrees) { return std::cos(degrees * std::numbers::pi / 180); }

namespace {

constexpr scalar kHuge = std::numeric_limits<scalar>::max();

/// Unit normals grouped: those within `cos_tol` of a group's first join it.
std::vector<Vec3> distinct_planes(const std::vector<Vec3>& normals, scalar cos_tol) {
    std::vector<Vec3> groups;
    for (const Vec3& n : normals) {
        if (std::none_of(groups.begin(), groups.end(), [&](const Vec3& g) { return std::abs(dot(g, n)) > cos_tol; })) groups.push_back(n);
    }
    return groups;
}

}  // namespace

std::vector<char> layer_flags(const PolyMesh& mesh, const std::vector<LayerSpec>& spec) {
    std::vector<char> flag(mesh.patches().size(), 0);
    for (std::size_t p = 0; p < spec.size(); ++p) flag[p] = spec[p].n_layers > 0 ? 1 : 0;
    return flag;
}

LayerPatch make_layer_patch(const PolyMesh& mesh, const std::vector<char>& layer_patch) {
    LayerPatch lp;
    lp.local.assign(static_cast<std::size_t>(mesh.n_points()), -1);
    lp.face_index.assign(static_cast<std::size_t>(mesh.n_faces()), -1);
    for (std::size_t p = 0; p < layer_patch.size(); ++p) {
        if (!layer_patch[p]) continue;
        const Patch& patch = mesh.patches()[p];
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            lp.face_index[static_cast<std::size_t>(f)] = static_cast<label>(lp.faces.size());
            lp.faces.push_back(f);
            lp.face_patch.push_back(static_cast<label>(p));
            lp.face_normal.push_back(mesh.face_areas()[static_cast<std::size_t>(f)] / mesh.face_mag_areas()[static_cast<std::size_t>(f)]);
            for (const label q : mesh.face(f)) {
                if (lp.local[static_cast<std::size_t>(q)] < 0) {
                    lp.local[static_cast<std::size_t>(q)] = static_cast<label>(lp.points.size());
                    lp.points.push_back(q);
                }
            }
        }
    }
    const std::size_t n = lp.points.size();
    lp.pf_offsets.assign(n + 1, 0);
    for (const label f : lp.faces) {
        for (const label q : mesh.face(f)) ++lp.pf_offsets[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)]) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) lp.pf_offsets[i + 1] += lp.pf_offsets[i];
    lp.pf.resize(static_cast<std::size_t>(lp.pf_offsets.back()));
    std::vector<label> fill(lp.pf_offsets.begin(), lp.pf_offsets.end() - 1);
    for (std::size_t i = 0; i < lp.faces.size(); ++i) {
        for (const label q : mesh.face(lp.faces[i])) {
            lp.pf[static_cast<std::size_t>(fill[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])]++)] = static_cast<label>(i);
        }
    }
    std::vector<std::pair<label, label>> edges;
    for (const label f : lp.faces) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const label a = lp.local[static_cast<std::size_t>(pts[i])], b = lp.local[static_cast<std::size_t>(pts[(i + 1) % pts.size()])];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    lp.pe_offsets.assign(n + 1, 0);
    for (const auto& [a, b] : edges) ++lp.pe_offsets[static_cast<std::size_t>(a) + 1], ++lp.pe_offsets[static_cast<std::size_t>(b) + 1];
    for (std::size_t i = 0; i < n; ++i) lp.pe_offsets[i + 1] += lp.pe_offsets[i];
    lp.pe.resize(static_cast<std::size_t>(lp.pe_offsets.back()));
    fill.assign(lp.pe_offsets.begin(), lp.pe_offsets.end() - 1);
    for (const auto& [a, b] : edges) {
        lp.pe[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
        lp.pe[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
    }
    // The boundary face across each edge of each layer face.
    lp.across_offsets.assign(1, 0);
    {
        const auto edge_faces = boundary_faces_on_edges(mesh, lp.faces);
        for (const label f : lp.faces) {
            const auto pts = mesh.face(f);
            for (std::size_t j = 0; j < pts.size(); ++j) {
                const auto& fs = edge_faces.at(edge_key(pts[j], pts[(j + 1) % pts.size()]));
                lp.across.push_back(fs.size() == 2 ? (fs[0] == f ? fs[1] : fs[0]) : -1);
            }
            lp.across_offsets.push_back(static_cast<label>(lp.across.size()));
        }
    }
    return lp;
}


PointExtrusion plan_extrusion(const PolyMesh& mesh, const LayerPatch& lp, const std::vector<LayerSpec>& spec, const LayerControls& c, scalar scale,
                              std::ostream& log) {
    const std::size_t nl = lp.points.size();
    // Per layer point: layers asked for, thicknesses, expansion (the spec of its face asking the most).
    std::vector<int> n_req(nl, 0);
    std::vector<scalar> total(nl, 0), min_thick(nl, 0), ratio(nl, 1);
    for (std::size_t i = 0; i < nl; ++i) {
        for (label k = lp.pf_offsets[i]; k < lp.pf_offsets[i + 1]; ++k) {
            const LayerSpec& l = spec[static_cast<std::size_t>(lp.face_patch[static_cast<std::size_t>(lp.pf[static_cast<std::size_t>(k)])])];
            if (l.n_layers > n_req[i]) {
                n_req[i] = l.n_layers;
                total[i] = l.total_thickness * scale;
                min_thick[i] = l.min_thickness * scale;
                ratio[i] = l.expansion_ratio;
            }
        }
    }
    const std::vector<scalar> requested(total);

    // Where layers cannot grow (stopped), and where they start from zero thickness (pinned: sharp
    // patch edges, warped faces), to get what the thickness smoothing gives them from round about.
    std::vector<char> stopped(nl, 0), pinned(nl, 0);
    const std::vector<char> layer_patch = layer_flags(mesh, spec);
    {
        // Patch edges by the layer faces using them: more than two, or a point whose rim edges
        // are not two (or none), is not a simple sheet; sharp edges stop the layers.
        std::unordered_map<std::uint64_t, std::vector<label>> edge_faces;
        for (std::size_t i = 0; i < lp.faces.size(); ++i) {
            const auto pts = mesh.face(lp.faces[i]);
            for (std::size_t j = 0; j < pts.size(); ++j) edge_faces[edge_key(pts[j], pts[(j + 1) % pts.size()])].push_back(static_cast<label>(i));
        }
        std::vector<int> rim_edges(nl, 0);
        label non_manifold = 0, pinched = 0, feature_edges = 0;
        const scalar feature_cos = cos_deg(c.feature_angle);
        for (const auto& [key, faces] : edge_faces) {
            const std::size_t a = static_cast<std::size_t>(lp.local[static_cast<std::size_t>(key >> 32)]);
            const std::size_t b = static_cast<std::size_t>(lp.local[static_cast<std::size_t>(key & 0xffffffffu)]);
            if (faces.size() == 1) {
                ++rim_edges[a], ++rim_edges[b];
            } else if (faces.size() > 2) {
                stopped[a] = stopped[b] = 1;
                ++non_manifold;
            } else if (dot(lp.face_normal[static_cast<std::size_t>(faces[0])], lp.face_normal[static_cast<std::size_t>(faces[1])]) < feature_cos) {
                pinned[a] = pinned[b] = 1;
                ++feature_edges;
            }
        }
        for (std::size_t i = 0; i < nl; ++i) {
            if (rim_edges[i] != 0 && rim_edges[i] != 2) stopped[i] = 1, ++pinched;
        }
        log << "Set displacement to zero on " << non_manifold << " edges of more than two patch faces and at " << pinched
            << " points where the patch's rim meets itself\n";
        log << "Handling feature edges (angle < " << c.feature_angle << ") ...\nSet displacement to zero for points on " << feature_edges << " feature edges (before thickness smoothing)\n";
    }
    // Warped faces: their points' spread along the face normal above maxFaceThicknessRatio times
    // the face's size.
    {
        label warped = 0;
        const auto P = mesh.points();
        for (std::size_t i = 0; i < lp.faces.size(); ++i) {
            const label f = lp.faces[i];
            const Vec3 xc = mesh.face_centres()[static_cast<std::size_t>(f)];
            scalar lo = kHuge, hi = -kHuge;
            for (const label q : mesh.face(f)) {
                const scalar h = dot(P[static_cast<std::size_t>(q)] - xc, lp.face_normal[i]);
                lo = std::min(lo, h), hi = std::max(hi, h);
            }
            if (hi - lo > c.max_face_thickness_ratio * std::sqrt(mesh.face_mag_areas()[static_cast<std::size_t>(f)])) {
                ++warped;
                for (const label q : mesh.face(f)) pinned[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])] = 1;
            }
        }
        log << "Set displacement to zero on " << warped << " warped faces\n";
    }

    // Extrusion directions: area-weighted point normals into the domain, smoothed over the patch.
    std::vector<Vec3> dir(nl, Vec3{});
    for (std::size_t i = 0; i < nl; ++i) {
        for (label k = lp.pf_offsets[i]; k < lp.pf_offsets[i + 1]; ++k) {
            const std::size_t f = static_cast<std::size_t>(lp.pf[static_cast<std::size_t>(k)]);
            dir[i] -= mesh.face_mag_areas()[static_cast<std::size_t>(lp.faces[f])] * lp.face_normal[f];
        }
        dir[i] = dir[i] / std::max(mag(dir[i]), std::numeric_limits<scalar>::min());
    }
    for (int it = 0; it < c.n_smooth_surface_normals; ++it) {
        std::vector<Vec3> next(dir);
        for (std::size_t i = 0; i < nl; ++i) {
            Vec3 sum{};
            for (label k = lp.pe_offsets[i]; k < lp.pe_offsets[i + 1]; ++k) sum += dir[static_cast<std::size_t>(lp.pe[static_cast<std::size_t>(k)])];
            const label n = lp.pe_offsets[i + 1] - lp.pe_offsets[i];
            if (n == 0) continue;
            const Vec3 v = 0.5 * dir[i] + 0.5 * sum / static_cast<scalar>(n);
            if (mag(v) > 0) next[i] = v / mag(v);
        }
        dir = std::move(next);
    }
    // Rim points: slide on the next patch if it is planar there (one plane or two) and the
    // direction is more than slipFeatureAngle off its normal; stop otherwise.
    std::vector<Constraint> rim(nl);
    {
        std::vector<std::vector<Vec3>> other_normals(nl);
        for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
            const Patch& patch = mesh.patches()[p];
            if (layer_patch[p] || patch.is_coupled()) continue;
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                for (const label q : mesh.face(f)) {
                    const label i = lp.local[static_cast<std::size_t>(q)];
                    if (i >= 0) other_normals[static_cast<std::size_t>(i)].push_back(mesh.face_areas()[static_cast<std::size_t>(f)] / mesh.face_mag_areas()[static_cast<std::size_t>(f)]);
                }
            }
        }
        const scalar plane_cos = cos_deg(10), slip_cos = cos_deg(c.slip_feature_angle);
        label slid = 0, stuck = 0;
        for (std::size_t i = 0; i < nl; ++i) {
            if (other_normals[i].empty()) continue;
            const std::vector<Vec3> planes = distinct_planes(other_normals[i], plane_cos);
            bool ok = planes.size() <= 2;
            if (ok && planes.size() == 1) ok = std::abs(dot(dir[i], planes[0])) < slip_cos;
            if (ok && planes.size() == 2) {
                const Vec3 t = cross(planes[0], planes[1]);
                ok = std::abs(dot(dir[i], t)) / mag(t) > std::sqrt(std::max(0.0, 1 - slip_cos * slip_cos));
            }
            if (ok) {
                for (const Vec3& n : planes) rim[i].add(n);
                const Vec3 v = rim[i].apply(dir[i]);
                ok = mag(v) > 1e-6;
                if (ok) dir[i] = v / mag(v);
            }
            if (ok) ++slid;
            else stopped[i] = 1, ++stuck;
        }
        log << "Rim points sliding on the next patch: " << slid << "; stopped there: " << stuck << "\n";
    }
    // nGrow: rings of faces round the stopped points stop too.
    for (int g = 0; g < c.n_grow; ++g) {
        std::vector<char> next(stopped);
        for (std::size_t f = 0; f < lp.faces.size(); ++f) {
            const auto pts = mesh.face(lp.faces[f]);
            const bool any = std::any_of(pts.begin(), pts.end(), [&](label q) { return stopped[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])]; });
            if (!any) continue;
            for (const label q : pts) next[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])] = 1;
        }
        stopped = std::move(next);
    }

    return PointExtrusion{std::move(n_req), std::move(total), requested, std::move(min_thick), std::move(ratio), std::move(stopped), std::move(pinned), std::move(dir)};
}

void settle_extrusion(const PolyMesh& mesh, const LayerPatch& lp, std::vector<char>& stopped, std::vector<char>& extrudes) {
    const std::size_t nl = lp.points.size();
    extrudes.assign(lp.faces.size(), 0);
    for (bool changed = true; changed;) {
        changed = false;
        std::vector<char> under(nl, 0);
        for (std::size_t i = 0; i < lp.faces.size(); ++i) {
            const auto pts = mesh.face(lp.faces[i]);
            extrudes[i] = std::none_of(pts.begin(), pts.end(), [&](label q) { return stopped[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])]; });
            if (extrudes[i]) {
                for (const label q : pts) under[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])] = 1;
            }
        }
        for (std::size_t i = 0; i < nl; ++i) {
            if (!stopped[i] && !under[i]) stopped[i] = 1, changed = true;
        }
        for (std::size_t i = 0; i < lp.faces.size(); ++i) {
            if (extrudes[i]) continue;
            const auto pts = mesh.face(lp.faces[i]);
            for (std::size_t j = 0; j < pts.size(); ++j) {
                const label g = lp.across[static_cast<std::size_t>(lp.across_offsets[i]) + j];
                if (g >= 0 && lp.face_index[static_cast<std::size_t>(g)] >= 0) continue;  // another layer face: it wraps or extrudes
                for (const label q : {pts[j], pts[(j + 1) % pts.size()]}) {
                    char& st = stopped[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])];
                    if (!st) st = 1, changed = true;
                }
            }
        }
    }
}

std::vector<scalar> taper_thickness(const PolyMesh& mesh, const LayerPatch& lp, PointExtrusion& x, int n_smooth, std::vector<char>& extrudes) {
    const std::size_t nl = lp.points.size();
    settle_extrusion(mesh, lp, x.stopped, extrudes);
    // Zero where layers stop, tapering towards there over the patch; an extruding point keeps at
    // least minThickness (so the taper itself stops nothing: layers end in a step that high).
    std::vector<scalar> t(nl);
    for (std::size_t i = 0; i < nl; ++i) t[i] = x.stopped[i] || x.pinned[i] ? 0 : x.total[i];
    for (int it = 0; it < n_smooth; ++it) {
        std::vector<scalar> next(t);
        for (std::size_t i = 0; i < nl; ++i) {
            const label n = lp.pe_offsets[i + 1] - lp.pe_offsets[i];
            if (n == 0 || x.stopped[i]) continue;
            scalar sum = 0;
            for (label k = lp.pe_offsets[i]; k < lp.pe_offsets[i + 1]; ++k) sum += t[static_cast<std::size_t>(lp.pe[static_cast<std::size_t>(k)])];
            next[i] = std::min(x.total[i], 0.5 * (t[i] + sum / static_cast<scalar>(n)));
        }
        t = std::move(next);
    }
    for (std::size_t i = 0; i < nl; ++i) t[i] = x.stopped[i] ? 0 : std::min(x.total[i], std::max(t[i], x.min_thick[i]));
    return t;
}

std::vector<Vec3> end_directions(const PolyMesh& mesh, const LayerPatch& lp, const PointNeighbours& nbrs, std::span<const Vec3> P0,
                                 const std::vector<Vec3>& dir, const std::vector<char>& stopped, const std::vector<char>& extrudes) {
    std::vector<Vec3> out(dir);
    std::vector<char> end(lp.points.size(), 0);
    for (std::size_t f = 0; f < lp.faces.size(); ++f) {
        if (extrudes[f]) continue;
        for (const label q : mesh.face(lp.faces[f])) {
            const std::size_t i = static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)]);
            if (!stopped[i]) end[i] = 1;
        }
    }
    const scalar min_cos = cos_deg(60);
    for (std::size_t i = 0; i < end.size(); ++i) {
        if (!end[i]) continue;
        const std::size_t p = static_cast<std::size_t>(lp.points[i]);
        scalar best = min_cos;
        for (const label r : nbrs.of(p)) {
            if (lp.local[static_cast<std::size_t>(r)] >= 0) continue;  // along the wall
            const Vec3 e = P0[static_cast<std::size_t>(r)] - P0[p];
            const scalar c = dot(e, dir[i]) / mag(e);
            if (c > best) best = c, out[i] = e / mag(e);
        }
    }
    return out;
}

}  // namespace froude::snappy
