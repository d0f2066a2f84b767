#include "layers.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <queue>
#include <unordered_map>

#include "froude/core/mesh/layer_extrusion.hpp"
#include "froude/core/mesh/motion_quality.hpp"
#include "mesh_motion.hpp"

namespace froude::snappy {

namespace {

constexpr scalar kHuge = std::numeric_limits<scalar>::max();
/// How far from the wall the shrinking moves the mesh, in layer thicknesses.
constexpr scalar kShrinkReach = 10;

scalar cos_deg(scalar deg) { return std::cos(deg * std::numbers::pi / 180); }

/// Distances along the mesh edges from `sources` (Dijkstra), and each point's nearest source;
/// fronts do not pass through points flagged in `stop` (they are reached, not crossed).
void edge_distance(const PointNeighbours& nbrs, std::span<const Vec3> P, const std::vector<label>& sources, const std::vector<char>& stop,
                   std::vector<scalar>& dist, std::vector<label>& nearest) {
    dist.assign(P.size(), kHuge);
    nearest.assign(P.size(), -1);
    using Item = std::pair<scalar, label>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    for (const label s : sources) {
        dist[static_cast<std::size_t>(s)] = 0;
        nearest[static_cast<std::size_t>(s)] = s;
        heap.emplace(0, s);
    }
    while (!heap.empty()) {
        const auto [d, p] = heap.top();
        heap.pop();
        const std::size_t q = static_cast<std::size_t>(p);
        if (d > dist[q]) continue;
        if (stop[q] && d > 0) continue;
        for (const label r : nbrs.of(q)) {
            const std::size_t rr = static_cast<std::size_t>(r);
            const scalar dr = d + mag(P[rr] - P[q]);
            if (dr < dist[rr]) {
                dist[rr] = dr;
                nearest[rr] = nearest[q];
                heap.emplace(dr, r);
            }
        }
    }
}

/// Unit normals grouped: those within `cos_tol` of a group's first join it.
std::vector<Vec3> distinct_planes(const std::vector<Vec3>& normals, scalar cos_tol) {
    std::vector<Vec3> groups;
    for (const Vec3& n : normals) {
        if (std::none_of(groups.begin(), groups.end(), [&](const Vec3& g) { return std::abs(dot(g, n)) > cos_tol; })) groups.push_back(n);
    }
    return groups;
}

/// The layered patches' faces and their points, with the addressing the driver needs.
struct LayerPatch {
    std::vector<label> faces;         ///< mesh faces
    std::vector<label> face_patch;    ///< per layer face: mesh patch
    std::vector<label> points;        ///< mesh points of the faces
    std::vector<label> local;         ///< per mesh point: index in points, or -1
    std::vector<label> pf_offsets, pf;  ///< per local point: its layer faces (indices in faces)
    std::vector<label> pe_offsets, pe;  ///< per local point: its neighbours along patch edges (local)
    std::vector<Vec3> face_normal;    ///< unit, out of the domain
};

std::vector<char> layer_flags(const PolyMesh& mesh, const std::vector<LayerSpec>& spec) {
    std::vector<char> flag(mesh.patches().size(), 0);
    for (std::size_t p = 0; p < spec.size(); ++p) flag[p] = spec[p].n_layers > 0 ? 1 : 0;
    return flag;
}

LayerPatch make_layer_patch(const PolyMesh& mesh, const std::vector<LayerSpec>& spec) {
    LayerPatch lp;
    lp.local.assign(static_cast<std::size_t>(mesh.n_points()), -1);
    for (std::size_t p = 0; p < spec.size(); ++p) {
        if (spec[p].n_layers <= 0) continue;
        const Patch& patch = mesh.patches()[p];
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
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
    return lp;
}

}  // namespace

void add_layers(PolyMesh& mesh, const Settings& s, scalar cell_size, std::ostream& log, LayerReport& report) {
    const LayerControls& c = s.layer_controls;
    std::vector<LayerSpec> spec(mesh.patches().size());
    for (std::size_t p = 0; p < spec.size(); ++p) {
        if (!mesh.patches()[p].is_coupled()) spec[p] = layer_spec(c, mesh.patches()[p].name);
    }
    // `layers` entries that name no patch: said, as OpenFOAM does.
    for (const std::string& key : c.layers->keys()) {
        const bool used = std::any_of(mesh.patches().begin(), mesh.patches().end(), [&](const Patch& p) {
            const Entry* e = c.layers->find(p.name);
            return e && e->key() == key;
        });
        if (!used) log << "warning: addLayersControls/layers/" << key << " matches no patch of the mesh\n";
    }
    log << "Layer thickness specified as " << c.specification << ".\n";
    simplify_patches(mesh, layer_flags(mesh, spec), c.feature_angle, 90, s.quality, log);
    log << "\n";
    const std::size_t np = static_cast<std::size_t>(mesh.n_points());
    const LayerPatch lp = make_layer_patch(mesh, spec);
    const std::size_t nl = lp.points.size();
    const scalar scale = c.relative_sizes ? cell_size : 1;
    if (lp.faces.empty()) {
        log << "No patch asks for layers: no layers added\n";
        return;
    }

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

    // Fronts from the wall: each point's nearest layer point; the medial axis where fronts of
    // directions more than minMedialAxisAngle apart meet, and where a fixed patch is reached.
    const PointNeighbours nbrs(mesh);
    const std::vector<Constraint> constraint = boundary_constraints(mesh, layer_patch);
    const std::vector<Vec3> P0(mesh.points().begin(), mesh.points().end());
    std::vector<char> fixed(np, 0);
    for (std::size_t q = 0; q < np; ++q) fixed[q] = constraint[q].n >= 3 && lp.local[q] < 0 ? 1 : 0;
    std::vector<scalar> d_wall, d_medial;
    std::vector<label> nearest, unused;
    edge_distance(nbrs, P0, lp.points, fixed, d_wall, nearest);
    std::vector<char> medial(np, 0);
    std::vector<scalar> medial_dist(nl, kHuge);
    {
        const scalar medial_cos = cos_deg(c.min_medial_axis_angle);
        auto mark = [&](std::size_t q) {
            medial[q] = 1;
            const label s0 = nearest[q];
            if (s0 < 0) return;
            scalar& md = medial_dist[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(s0)])];
            md = std::min(md, d_wall[q]);
        };
        for (std::size_t q = 0; q < np; ++q) {
            if (nearest[q] < 0) continue;
            if (fixed[q]) {
                mark(q);
                continue;
            }
            if (lp.local[q] >= 0) continue;
            const Vec3 v0 = P0[q] - P0[static_cast<std::size_t>(nearest[q])];
            for (const label r : nbrs.of(q)) {
                const std::size_t rr = static_cast<std::size_t>(r);
                if (nearest[rr] < 0 || nearest[rr] == nearest[q] || lp.local[rr] >= 0) continue;
                const Vec3 v1 = P0[rr] - P0[static_cast<std::size_t>(nearest[rr])];
                // Fronts from walls facing apart, whose sources are not just neighbours.
                const scalar apart = mag(P0[static_cast<std::size_t>(nearest[q])] - P0[static_cast<std::size_t>(nearest[rr])]);
                if (dot(v0, v1) < medial_cos * mag(v0) * mag(v1) && apart > std::max(d_wall[q], d_wall[rr])) {
                    mark(q);
                    break;
                }
            }
        }
        // Points whose own front met no medial point take their patch neighbours' distance.
        for (int sweep = 0; sweep < 100; ++sweep) {
            bool changed = false;
            for (std::size_t i = 0; i < nl; ++i) {
                for (label k = lp.pe_offsets[i]; k < lp.pe_offsets[i + 1]; ++k) {
                    const std::size_t j = static_cast<std::size_t>(lp.pe[static_cast<std::size_t>(k)]);
                    if (medial_dist[j] == kHuge) continue;
                    const scalar via = medial_dist[j] + mag(P0[static_cast<std::size_t>(lp.points[i])] - P0[static_cast<std::size_t>(lp.points[j])]);
                    if (via < medial_dist[i]) medial_dist[i] = via, changed = true;
                }
            }
            if (!changed) break;
        }
    }
    {
        std::vector<label> medial_points;
        for (std::size_t q = 0; q < np; ++q) {
            if (medial[q]) medial_points.push_back(static_cast<label>(q));
        }
        const std::vector<char> none(np, 0);
        edge_distance(nbrs, P0, medial_points, none, d_medial, unused);
    }
    label reduced = 0;
    for (std::size_t i = 0; i < nl; ++i) {
        if (total[i] > c.max_thickness_to_medial_ratio * medial_dist[i]) {
            total[i] = c.max_thickness_to_medial_ratio * medial_dist[i];
            ++reduced;
        }
    }
    log << "Reducing layer thickness at " << reduced << " nodes where thickness to medial axis distance is large\n";
    {
        std::vector<std::pair<scalar, scalar>> sums(mesh.patches().size(), {0, 0});
        std::vector<label> counts(mesh.patches().size(), 0);
        for (std::size_t f = 0; f < lp.faces.size(); ++f) {
            scalar t = 0;
            const auto pts = mesh.face(lp.faces[f]);
            for (const label q : pts) t += total[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])];
            t /= static_cast<scalar>(pts.size());
            const std::size_t p = static_cast<std::size_t>(lp.face_patch[f]);
            const LayerSpec& l = spec[p];
            sums[p].first += t * l.first_thickness / l.total_thickness;
            sums[p].second += t;
            ++counts[p];
        }
        log << "\npatch faces    layers avg thickness[m]\n                     near-wall overall\n----- -----    ------ --------- -------\n";
        for (std::size_t p = 0; p < spec.size(); ++p) {
            if (!counts[p]) continue;
            log << std::left << std::setw(6) << mesh.patches()[p].name << " " << std::setw(8) << counts[p] << " " << std::setw(6) << spec[p].n_layers << " "
                << std::setw(9) << sums[p].first / counts[p] << " " << sums[p].second / counts[p] << std::right << "\n";
        }
        log << "\n";
    }

    // A face extrudes when all its points do; a point extrudes only under an extruded face; a
    // face left out keeps to the wall and its cell wraps round the layers' end, which it cannot
    // do at the rim (where the layers slide along another patch): points there stop too.
    std::vector<label> face_index(static_cast<std::size_t>(mesh.n_faces()), -1);
    for (std::size_t i = 0; i < lp.faces.size(); ++i) face_index[static_cast<std::size_t>(lp.faces[i])] = static_cast<label>(i);
    std::vector<label> across_offsets{0}, across;  // per layer face and edge: the boundary face across
    {
        std::unordered_map<std::uint64_t, std::vector<label>> edge_faces;
        for (const label f : lp.faces) {
            const auto pts = mesh.face(f);
            for (std::size_t j = 0; j < pts.size(); ++j) edge_faces.try_emplace(edge_key(pts[j], pts[(j + 1) % pts.size()]));
        }
        for (label f = mesh.n_internal_faces(); f < mesh.n_faces(); ++f) {
            const auto pts = mesh.face(f);
            for (std::size_t j = 0; j < pts.size(); ++j) {
                const auto it = edge_faces.find(edge_key(pts[j], pts[(j + 1) % pts.size()]));
                if (it != edge_faces.end()) it->second.push_back(f);
            }
        }
        for (const label f : lp.faces) {
            const auto pts = mesh.face(f);
            for (std::size_t j = 0; j < pts.size(); ++j) {
                const auto& fs = edge_faces.at(edge_key(pts[j], pts[(j + 1) % pts.size()]));
                across.push_back(fs.size() == 2 ? (fs[0] == f ? fs[1] : fs[0]) : -1);
            }
            across_offsets.push_back(static_cast<label>(across.size()));
        }
    }
    std::vector<char> extrudes(lp.faces.size(), 0);
    auto settle = [&] {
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
                    const label g = across[static_cast<std::size_t>(across_offsets[i]) + j];
                    if (g >= 0 && face_index[static_cast<std::size_t>(g)] >= 0) continue;  // another layer face: it wraps or extrudes
                    for (const label q : {pts[j], pts[(j + 1) % pts.size()]}) {
                        char& st = stopped[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])];
                        if (!st) st = 1, changed = true;
                    }
                }
            }
        }
    };

    // The shrinking, layer insertion and check, until no layer cell fails.
    const FacesInError initial = faces_in_error(mesh, s.quality);
    std::vector<Vec3> disp(np);
    LayeredMesh result;
    for (int iter = 0;; ++iter) {
        const bool last = iter + 1 >= std::max(1, c.n_layer_iter);
        const MotionQualityLimits& limits = iter >= c.n_relaxed_iter ? s.relaxed_quality : s.quality;
        log << "Layer addition iteration " << iter << "\n--------------------------\n";
        // Thickness: none where layers stop, tapering towards there over the patch
        // (nSmoothThickness sweeps, never growing); too thin to extrude is stopped too.
        std::vector<scalar> t(nl);
        for (int pass = 0; pass < 2; ++pass) {
            settle();
            for (std::size_t i = 0; i < nl; ++i) t[i] = stopped[i] || pinned[i] ? 0 : total[i];
            for (int it = 0; it < c.n_smooth_thickness; ++it) {
                std::vector<scalar> next(t);
                for (std::size_t i = 0; i < nl; ++i) {
                    const label n = lp.pe_offsets[i + 1] - lp.pe_offsets[i];
                    if (n == 0 || stopped[i]) continue;
                    scalar sum = 0;
                    for (label k = lp.pe_offsets[i]; k < lp.pe_offsets[i + 1]; ++k) sum += t[static_cast<std::size_t>(lp.pe[static_cast<std::size_t>(k)])];
                    next[i] = std::min(total[i], 0.5 * (t[i] + sum / static_cast<scalar>(n)));
                }
                t = std::move(next);
            }
            for (std::size_t i = 0; i < nl; ++i) {
                if (!stopped[i] && t[i] < min_thick[i]) stopped[i] = 1;
            }
        }
        settle();
        for (std::size_t i = 0; i < nl; ++i) {
            if (stopped[i]) t[i] = 0;
        }

        // Displacement: the nearest layer point's, weighted towards zero at the medial axis.
        std::vector<Vec3> wall_disp(nl);
        for (std::size_t i = 0; i < nl; ++i) wall_disp[i] = stopped[i] ? Vec3{} : t[i] * dir[i];
        for (std::size_t q = 0; q < np; ++q) {
            const label i = lp.local[q];
            if (i >= 0) {
                disp[q] = wall_disp[static_cast<std::size_t>(i)];
                continue;
            }
            disp[q] = Vec3{};
            if (nearest[q] < 0 || fixed[q] || d_medial[q] == kHuge) continue;
            // Towards zero at the medial axis, and within kShrinkReach thicknesses of the wall:
            // the mesh further out (where refinement leaves faces near the limits) stays.
            const std::size_t src = static_cast<std::size_t>(lp.local[static_cast<std::size_t>(nearest[q])]);
            const scalar reach = kShrinkReach * t[src];
            const scalar w = std::min(d_medial[q] / (d_wall[q] + d_medial[q]), reach > 0 ? std::max(0.0, 1 - d_wall[q] / reach) : 0.0);
            const Vec3 d = w * wall_disp[src];
            disp[q] = constraint[q].apply(d);
        }
        for (int it = 0; it < c.n_smooth_normals; ++it) {
            std::vector<Vec3> next(disp);
            for (std::size_t q = 0; q < np; ++q) {
                if (lp.local[q] >= 0 || fixed[q] || dot(disp[q], disp[q]) == 0) continue;
                Vec3 sum{};
                const auto nb = nbrs.of(q);
                for (const label r : nb) sum += disp[static_cast<std::size_t>(r)];
                next[q] = constraint[q].apply(sum / static_cast<scalar>(nb.size()));
            }
            disp = std::move(next);
        }
        move_with_quality(mesh, P0, disp, nbrs, limits, c.n_relax_iter, initial.faces, log);
        // Layers where the points moved far enough.
        const std::vector<Vec3> P(mesh.points().begin(), mesh.points().end());
        label thin = 0;
        for (std::size_t i = 0; i < nl; ++i) {
            const std::size_t q = static_cast<std::size_t>(lp.points[i]);
            if (!stopped[i] && dot(P[q] - P0[q], dir[i]) < min_thick[i]) {
                ++thin;  // the quality checks held it back: no layers there next time
                stopped[i] = 1;
            }
        }
        log << "Points the mesh could not move by minThickness: " << thin << "\n";
        settle();
        LayerExtrusion x;
        x.point_layers.assign(np, 0);
        x.wall = P0;
        x.expansion.assign(np, 1);
        x.wrap_patches = layer_patch;
        for (std::size_t i = 0; i < lp.faces.size(); ++i) {
            if (extrudes[i]) x.faces.push_back(lp.faces[i]);
        }
        for (std::size_t i = 0; i < nl; ++i) {
            if (stopped[i]) continue;
            const std::size_t q = static_cast<std::size_t>(lp.points[i]);
            x.point_layers[q] = n_req[i];
            x.expansion[q] = ratio[i];
        }
        result = froude::add_layers(mesh, x);
        // Check the new cells' faces.
        std::vector<char> check(static_cast<std::size_t>(result.mesh.n_faces()), 0);
        const auto co = result.mesh.cell_face_offsets();
        const auto cl = result.mesh.cell_face_labels();
        auto check_cell = [&](std::size_t cell) {
            for (label k = co[cell]; k < co[cell + 1]; ++k) check[static_cast<std::size_t>(cl[static_cast<std::size_t>(k)])] = 1;
        };
        for (std::size_t cell = static_cast<std::size_t>(mesh.n_cells()); cell < static_cast<std::size_t>(result.mesh.n_cells()); ++cell) check_cell(cell);
        std::vector<label> wrapped_face_of(static_cast<std::size_t>(mesh.n_cells()), -1);  // a wrapping cell's wrapping face
        for (const label f : result.wrapped) {
            const label cell = mesh.owner()[static_cast<std::size_t>(f)];
            wrapped_face_of[static_cast<std::size_t>(cell)] = f;
            check_cell(static_cast<std::size_t>(cell));
        }
        const FacesInError errors = faces_in_error(result.mesh, limits, &check);
        // The layer faces under failing cells stop extruding.
        std::vector<char> remove(lp.faces.size(), 0);
        std::unordered_map<label, std::size_t> layer_index;
        for (std::size_t i = 0; i < lp.faces.size(); ++i) layer_index.emplace(lp.faces[i], i);
        label removed = 0;
        auto stop_under = [&](label cell) {
            label f = result.layer_face[static_cast<std::size_t>(cell)];
            if (f < 0 && cell < mesh.n_cells()) f = wrapped_face_of[static_cast<std::size_t>(cell)];
            if (f < 0) return;
            const std::size_t i = layer_index.at(f);
            if (remove[i]) return;
            remove[i] = 1;
            ++removed;
            for (const label q : mesh.face(f)) stopped[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])] = 1;
        };
        for (const label f : errors.faces) {
            stop_under(result.mesh.owner()[static_cast<std::size_t>(f)]);
            if (f < result.mesh.n_internal_faces()) stop_under(result.mesh.neighbour()[static_cast<std::size_t>(f)]);
        }
        const label extruded = static_cast<label>(x.faces.size());
        log << "Extruding " << extruded << " out of " << lp.faces.size() << " faces (" << 100.0 * static_cast<double>(extruded) / static_cast<double>(lp.faces.size())
            << "%). Removed extrusion at " << removed << " faces.\n\n";
        report.iterations = iter + 1;
        report.faces_in_error = static_cast<label>(errors.faces.size());
        if (removed == 0 && thin == 0) break;
        if (last) {
            log << "warning: after nLayerIter " << c.n_layer_iter << " iterations " << errors.faces.size() << " faces of the layer cells still fail the quality checks and "
                << thin << " points are off the wall by less than minThickness\n";
            break;
        }
        mesh.move_points(P0);
    }

    // Report: per patch, layer cells per face and the thickness reached.
    label added = 0, asked = 0;
    const auto P = result.mesh.points();
    std::vector<label> cells_on(static_cast<std::size_t>(mesh.n_faces()), 0);
    for (std::size_t cell = static_cast<std::size_t>(mesh.n_cells()); cell < result.layer_face.size(); ++cell) ++cells_on[static_cast<std::size_t>(result.layer_face[cell])];
    for (std::size_t p = 0; p < spec.size(); ++p) {
        if (spec[p].n_layers <= 0) continue;
        PatchLayers r;
        r.patch = mesh.patches()[p].name;
        r.requested = spec[p].n_layers;
        scalar reached = 0, wanted = 0;
        for (std::size_t f = 0; f < lp.faces.size(); ++f) {
            if (lp.face_patch[f] != static_cast<label>(p)) continue;
            ++r.faces;
            r.layer_cells += cells_on[static_cast<std::size_t>(lp.faces[f])];
            const auto pts = mesh.face(lp.faces[f]);
            scalar t = 0, w = 0;
            for (const label q : pts) {
                t += mag(P[static_cast<std::size_t>(q)] - P0[static_cast<std::size_t>(q)]);
                w += requested[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])];
            }
            reached += t / static_cast<scalar>(pts.size());
            wanted += w / static_cast<scalar>(pts.size());
        }
        r.thickness = r.faces ? reached / static_cast<scalar>(r.faces) : 0;
        r.requested_thickness = r.faces ? wanted / static_cast<scalar>(r.faces) : 0;
        added += r.layer_cells;
        asked += r.faces * r.requested;
        report.patches.push_back(r);
    }
    log << "Added " << added << " out of " << asked << " cells (" << (asked ? 100.0 * static_cast<double>(added) / static_cast<double>(asked) : 0) << "%).\n\n";
    log << "patch faces    layers   overall thickness\n                       [m]       [%]\n----- -----    ------   ---       ---\n";
    for (const PatchLayers& r : report.patches) {
        log << std::left << std::setw(6) << r.patch << " " << std::setw(8) << r.faces << " " << std::setw(8)
            << (r.faces ? static_cast<double>(r.layer_cells) / static_cast<double>(r.faces) : 0) << " " << std::setw(9) << r.thickness << " "
            << (r.requested_thickness > 0 ? 100 * r.thickness / r.requested_thickness : 0) << std::right << "\n";
    }
    log << "\nLayer mesh : cells:" << result.mesh.n_cells() << "  faces:" << result.mesh.n_faces() << "  points:" << result.mesh.n_points() << "\n";
    mesh = std::move(result.mesh);
}

}  // namespace froude::snappy
