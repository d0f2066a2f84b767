#include "snapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "froude/core/mesh/triangle_search.hpp"
#include "mesh_motion.hpp"

namespace froude::snappy {

void snap(PolyMesh& mesh, const Settings& s, const std::vector<label>& surface_patches, std::ostream& log, SnapReport& report) {
    const SnapControls& c = s.snap_controls;
    const label np = mesh.n_points();
    const PointNeighbours nbrs(mesh);
    const auto& offs = nbrs.offsets;
    const auto& nbr = nbrs.labels;
    // Boundary points: surface points (free to snap), constrained ones (sliding or fixed).
    std::vector<char> on_surface(static_cast<std::size_t>(np), 0), surface_patch(mesh.patches().size(), 0);
    for (const label p : surface_patches) surface_patch[static_cast<std::size_t>(p)] = 1;
    const std::vector<Constraint> constraint = boundary_constraints(mesh, surface_patch);
    std::vector<scalar> snap_dist(static_cast<std::size_t>(np), 0);
    const auto P0 = mesh.points();
    for (const label p : surface_patches) {
        const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            for (const label q : mesh.face(f)) on_surface[static_cast<std::size_t>(q)] = 1;
        }
    }
    // Reach: tolerance times the longest mesh edge at the point (OpenFOAM's snap distance).
    for (std::size_t q = 0; q < on_surface.size(); ++q) {
        if (!on_surface[q]) continue;
        ++report.patch_points;
        for (label k = offs[q]; k < offs[q + 1]; ++k) {
            snap_dist[q] = std::max(snap_dist[q], c.tolerance * mag(P0[static_cast<std::size_t>(nbr[static_cast<std::size_t>(k)])] - P0[q]));
        }
    }
    // A simple sheet at a point: its surface-patch faces there form one fan (as many distinct
    // patch edges at the point as faces, when the point is inside the patch). 1: simple, 0: not.
    std::vector<char> manifold_fan(static_cast<std::size_t>(np), 1);
    {
        std::vector<std::pair<label, label>> point_edge;  // (point, other end) over the surface patches' faces
        std::vector<label> faces_at(static_cast<std::size_t>(np), 0);
        for (const label p : surface_patches) {
            const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                const auto pts = mesh.face(f);
                for (std::size_t i = 0; i < pts.size(); ++i) {
                    ++faces_at[static_cast<std::size_t>(pts[i])];
                    point_edge.emplace_back(pts[i], pts[(i + 1) % pts.size()]);
                    point_edge.emplace_back(pts[i], pts[(i + pts.size() - 1) % pts.size()]);
                }
            }
        }
        std::sort(point_edge.begin(), point_edge.end());
        std::vector<label> edge_uses(static_cast<std::size_t>(np), 0), distinct(static_cast<std::size_t>(np), 0);
        for (std::size_t i = 0; i < point_edge.size(); ++i) {
            if (i == 0 || point_edge[i] != point_edge[i - 1]) ++distinct[static_cast<std::size_t>(point_edge[i].first)];
        }
        // Inside a manifold sheet each edge at the point is shared by two of its faces.
        for (std::size_t q = 0; q < manifold_fan.size(); ++q) {
            if (on_surface[q]) manifold_fan[q] = distinct[q] == faces_at[q] && constraint[q].n == 0 ? 1 : 0;
        }
    }
    log << "Snapping " << report.patch_points << " points of the surfaces' patches; " << (s.has_features ? c.n_feature_snap_iter : 1)
        << " morph iteration(s)\n";

    // Explicit feature snapping: the edges of the features' edge meshes, their points where three or
    // more edges meet, and each surface point's surface-patch faces.
    std::unique_ptr<SegmentSearch> feature_edges;
    std::vector<Vec3> feature_points;
    std::vector<label> pf_offs(static_cast<std::size_t>(np) + 1, 0), pf;
    const bool attract_features = s.has_features && c.explicit_feature_snap;
    if (attract_features) {
        std::vector<std::array<Vec3, 2>> segments;
        for (const FeatureEdges& fe : s.features) {
            std::vector<int> degree(fe.points.size(), 0);
            for (const auto& e : fe.edges) {
                segments.push_back({fe.points[static_cast<std::size_t>(e[0])], fe.points[static_cast<std::size_t>(e[1])]});
                ++degree[static_cast<std::size_t>(e[0])];
                ++degree[static_cast<std::size_t>(e[1])];
            }
            for (std::size_t i = 0; i < degree.size(); ++i) {
                if (degree[i] >= 3) feature_points.push_back(fe.points[i]);
            }
        }
        feature_edges = std::make_unique<SegmentSearch>(segments);
        for (const label p : surface_patches) {
            const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                for (const label q : mesh.face(f)) ++pf_offs[static_cast<std::size_t>(q) + 1];
            }
        }
        for (std::size_t i = 0; i < static_cast<std::size_t>(np); ++i) pf_offs[i + 1] += pf_offs[i];
        pf.resize(static_cast<std::size_t>(pf_offs.back()));
        std::vector<label> fill(pf_offs.begin(), pf_offs.end() - 1);
        for (const label p : surface_patches) {
            const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                for (const label q : mesh.face(f)) pf[static_cast<std::size_t>(fill[static_cast<std::size_t>(q)]++)] = f;
            }
        }
        log << "Explicit feature snapping: " << segments.size() << " feature edges, " << feature_points.size() << " feature points\n";
    }
    const scalar feature_cos = std::cos(s.feature_angle * 3.14159265358979323846 / 180);
    // Where the surface normals at a point's patch faces fall into two directions or more (further
    // apart than the feature angle) the point belongs on a feature edge, three or more a feature
    // point: the nearest one within reach replaces the nearest surface point.
    auto attract_to_features = [&](std::span<const Vec3> P, std::vector<Vec3>& d) {
        if (!attract_features) return;
        std::vector<Vec3> face_normal(static_cast<std::size_t>(mesh.n_faces()));
        for (const label p : surface_patches) {
            const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                scalar best = std::numeric_limits<scalar>::max();
                for (const MeshedSurface& m : s.surfaces) {
                    const SurfaceHit h = m.surface->nearest(mesh.face_centres()[static_cast<std::size_t>(f)]);
                    if (h.t < best) {
                        best = h.t;
                        face_normal[static_cast<std::size_t>(f)] = h.normal;
                    }
                }
            }
        }
        label n_point = 0, n_edge = 0, n_rest = 0;
        std::vector<Vec3> groups;
        for (std::size_t q = 0; q < static_cast<std::size_t>(np); ++q) {
            if (!on_surface[q]) continue;
            groups.clear();
            for (label k = pf_offs[q]; k < pf_offs[q + 1]; ++k) {
                const Vec3& n = face_normal[static_cast<std::size_t>(pf[static_cast<std::size_t>(k)])];
                if (std::none_of(groups.begin(), groups.end(), [&](const Vec3& g) { return dot(g, n) > feature_cos; })) groups.push_back(n);
            }
            std::optional<Vec3> target;
            if (groups.size() >= 3 && !feature_points.empty()) {
                scalar best = snap_dist[q];
                for (const Vec3& fp : feature_points) {
                    const scalar dist = mag(fp - P[q]);
                    if (dist < best) {
                        best = dist;
                        target = fp;
                    }
                }
                if (target) ++n_point;
            }
            if (!target && groups.size() >= 2) {
                const auto h = feature_edges->nearest(P[q]);
                if (h && h->t <= snap_dist[q]) {
                    target = h->point;
                    ++n_edge;
                }
            }
            if (!target) {
                ++n_rest;
                continue;
            }
            d[q] = constraint[q].apply(*target - P[q]);
        }
        log << "Feature analysis : attracted to feature point " << n_point << ", feature edge " << n_edge << ", rest (nearest surface point) " << n_rest << "\n";
    };

    auto wanted_displacement = [&](std::span<const Vec3> P, std::vector<Vec3>& d) {
        d.assign(static_cast<std::size_t>(np), Vec3{});
        double sum = 0, lo = std::numeric_limits<double>::max(), hi = 0;
        label n = 0;
        for (std::size_t q = 0; q < on_surface.size(); ++q) {
            if (!on_surface[q]) continue;
            scalar best = std::numeric_limits<scalar>::max();
            Vec3 to{};
            for (const MeshedSurface& m : s.surfaces) {
                const SurfaceHit h = m.surface->nearest(P[q]);
                if (h.t < best) {
                    best = h.t;
                    to = h.point;
                }
            }
            if (best > snap_dist[q]) continue;  // no surface within reach: stays
            d[q] = constraint[q].apply(to - P[q]);
            const double m = mag(d[q]);
            sum += m;
            lo = std::min(lo, m);
            hi = std::max(hi, m);
            ++n;
        }
        log << "Wanted displacement : average:" << (n ? sum / static_cast<double>(n) : 0) << " min:" << (n ? lo : 0) << " max:" << hi << "\n";
        return hi;
    };

    const int morph_iterations = s.has_features ? std::max(1, c.n_feature_snap_iter) : 1;
    std::vector<Vec3> d, base(P0.begin(), P0.end());
    FacesInError errors = faces_in_error(mesh, s.quality);
    log << "Checking initial mesh ...\n" << format_faces_in_error(errors, s.quality);
    const std::vector<label> initial_errors = errors.faces;
    // Spreads the boundary displacement d into the mesh (Jacobi sweeps of the edge-neighbour average
    // on the free points), then moves the mesh from `base`, scaling the displacement down where
    // faces fail the quality checks; `base` becomes the new positions.
    auto spread_and_move = [&](std::vector<Vec3>& disp) {
        // Spread into the mesh: Jacobi sweeps of the edge-neighbour average on the free points. A
        // sweep reaches one edge further: only the points within reach of a moving one are swept.
        std::vector<char> active(static_cast<std::size_t>(np), 0);
        std::vector<label> front;
        auto activate_neighbours = [&](std::size_t q) {
            for (label k = offs[q]; k < offs[q + 1]; ++k) {
                const std::size_t r = static_cast<std::size_t>(nbr[static_cast<std::size_t>(k)]);
                if (active[r] || on_surface[r] || constraint[r].n >= 3) continue;
                active[r] = 1;
                front.push_back(static_cast<label>(r));
            }
        };
        for (std::size_t q = 0; q < static_cast<std::size_t>(np); ++q) {
            if (dot(disp[q], disp[q]) > 0) activate_neighbours(q);
        }
        std::vector<Vec3> next(disp);
        std::vector<label> swept;
        for (int sweep = 0; sweep < c.n_solve_iter && !front.empty(); ++sweep) {
            const std::size_t fresh = swept.size();  // the points this sweep reaches first
            swept.insert(swept.end(), front.begin(), front.end());
            front.clear();
            for (const label qq : swept) {
                const std::size_t q = static_cast<std::size_t>(qq);
                Vec3 sum{};
                for (label k = offs[q]; k < offs[q + 1]; ++k) sum += disp[static_cast<std::size_t>(nbr[static_cast<std::size_t>(k)])];
                next[q] = constraint[q].apply(sum / static_cast<scalar>(offs[q + 1] - offs[q]));
            }
            for (const label qq : swept) disp[static_cast<std::size_t>(qq)] = next[static_cast<std::size_t>(qq)];
            if (sweep + 1 < c.n_solve_iter) {
                // Only the points first reached now can have neighbours not yet active.
                const std::size_t n_swept = swept.size();
                for (std::size_t i = fresh; i < n_swept; ++i) activate_neighbours(static_cast<std::size_t>(swept[i]));
            }
        }
        const MoveResult moved = move_with_quality(mesh, base, disp, nbrs, s.quality, c.n_relax_iter, initial_errors, log);
        errors = moved.errors;
        base.assign(mesh.points().begin(), mesh.points().end());
    };

    // Patch smoothing first (nSmoothPatch): each surface point towards the area-weighted mean of its
    // patch faces' centres, sliding where it must; points where the patch is not a simple sheet
    // (a baffle's rim, more than one face fan) stay.
    {
        std::vector<Vec3> sum(static_cast<std::size_t>(np), Vec3{});
        std::vector<scalar> weight(static_cast<std::size_t>(np), 0);
        for (int it = 0; it < c.n_smooth_patch; ++it) {
            log << "Smoothing patch points: iteration " << it << "\n";
            std::fill(sum.begin(), sum.end(), Vec3{});
            std::fill(weight.begin(), weight.end(), 0);
            for (const label p : surface_patches) {
                const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
                for (label f = patch.start; f < patch.start + patch.size; ++f) {
                    const scalar a = mesh.face_mag_areas()[static_cast<std::size_t>(f)];
                    for (const label q : mesh.face(f)) {
                        sum[static_cast<std::size_t>(q)] += a * mesh.face_centres()[static_cast<std::size_t>(f)];
                        weight[static_cast<std::size_t>(q)] += a;
                    }
                }
            }
            std::vector<Vec3> step(static_cast<std::size_t>(np), Vec3{});
            for (std::size_t q = 0; q < step.size(); ++q) {
                if (!on_surface[q] || manifold_fan[q] != 1 || weight[q] <= 0) continue;
                step[q] = constraint[q].apply(sum[q] / weight[q] - base[q]);
            }
            spread_and_move(step);
        }
    }
    for (int it = 0; it < morph_iterations; ++it) {
        log << "\nMorph iteration " << it << "\n";
        const double wanted = wanted_displacement(base, d);
        if (it == 0) report.max_wanted = wanted;
        if (wanted <= 0) break;
        attract_to_features(base, d);
        spread_and_move(d);
        base.assign(mesh.points().begin(), mesh.points().end());
    }
    // What is left: each surface point's distance from the surfaces.
    label worst = -1, far = 0;
    for (std::size_t q = 0; q < on_surface.size(); ++q) {
        if (!on_surface[q]) continue;
        scalar best = std::numeric_limits<scalar>::max();
        for (const MeshedSurface& m : s.surfaces) best = std::min(best, m.surface->nearest(base[q]).t);
        if (best > report.max_remaining) worst = static_cast<label>(q);
        report.max_remaining = std::max(report.max_remaining, static_cast<double>(best));
        far += best > 0.1 * snap_dist[q] / c.tolerance ? 1 : 0;
    }
    if (worst >= 0) {
        const Vec3& x = base[static_cast<std::size_t>(worst)];
        log << "Surface points further than a tenth of their edge from the surface: " << far << "; the furthest at (" << x[0] << " " << x[1] << " " << x[2] << ")\n";
    }
    report.faces_in_error = static_cast<label>(errors.faces.size());
    log << "Snapped: largest distance left between a patch point and its surface " << report.max_remaining << "\n";
    // Faces snapping made coplanar within planarAngle become one, and the points left in the
    // middle of straight edges go.
    std::vector<char> surface_flag(mesh.patches().size(), 0);
    for (const label p : surface_patches) surface_flag[static_cast<std::size_t>(p)] = 1;
    simplify_patches(mesh, surface_flag, s.planar_angle, s.planar_angle, s.quality, log);
}

}  // namespace froude::snappy
