#include "layer_shrink.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace froude::snappy {

namespace {

constexpr scalar kHuge = std::numeric_limits<scalar>::max();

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

}  // namespace

WallFronts wall_fronts(const PolyMesh& mesh, const LayerPatch& lp, const std::vector<char>& layer_patch, const LayerControls& c, std::vector<scalar>& total,
                       std::ostream& log) {
    const std::size_t np = static_cast<std::size_t>(mesh.n_points()), nl = lp.points.size();
    // Fronts from the wall: each point's nearest layer point; the medial axis where fronts of
    // directions more than minMedialAxisAngle apart meet, and where a fixed patch is reached.
    PointNeighbours nbrs(mesh);
    std::vector<Constraint> constraint = boundary_constraints(mesh, layer_patch);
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
    return WallFronts{std::move(nbrs), std::move(constraint), std::move(fixed), std::move(d_wall), std::move(d_medial), std::move(nearest)};
}

std::vector<Vec3> shrink_displacement(const LayerPatch& lp, const WallFronts& w, const std::vector<Vec3>& wall_disp, const std::vector<scalar>& t, int n_smooth) {
    const std::size_t np = w.fixed.size();
    std::vector<Vec3> disp(np);
    for (std::size_t q = 0; q < np; ++q) {
        const label i = lp.local[q];
        if (i >= 0) {
            disp[q] = wall_disp[static_cast<std::size_t>(i)];
            continue;
        }
        disp[q] = Vec3{};
        if (w.nearest[q] < 0 || w.fixed[q] || w.d_medial[q] == kHuge) continue;
        // Towards zero at the medial axis, and within kShrinkReach thicknesses of the wall:
        // the mesh further out (where refinement leaves faces near the limits) stays.
        const std::size_t src = static_cast<std::size_t>(lp.local[static_cast<std::size_t>(w.nearest[q])]);
        const scalar reach = kShrinkReach * t[src];
        const scalar weight = std::min(w.d_medial[q] / (w.d_wall[q] + w.d_medial[q]), reach > 0 ? std::max(0.0, 1 - w.d_wall[q] / reach) : 0.0);
        const Vec3 d = weight * wall_disp[src];
        disp[q] = w.constraint[q].apply(d);
    }
    for (int it = 0; it < n_smooth; ++it) {
        std::vector<Vec3> next(disp);
        for (std::size_t q = 0; q < np; ++q) {
            if (lp.local[q] >= 0 || w.fixed[q] || dot(disp[q], disp[q]) == 0) continue;
            Vec3 sum{};
            const auto nb = w.nbrs.of(q);
            for (const label r : nb) sum += disp[static_cast<std::size_t>(r)];
            next[q] = w.constraint[q].apply(sum / static_cast<scalar>(nb.size()));
        }
        disp = std::move(next);
    }
    return disp;
}

}  // namespace froude::snappy
