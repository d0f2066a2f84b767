#include "snapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "froude/core/mesh/triangle_search.hpp"

namespace froude::snappy {

namespace {

/// How a boundary point may move: freely (interior or meshed surface), in a plane or along a line
/// (symmetry patches), or not at all (other patches).
struct Constraint {
    int n = 0;  ///< number of normals removed (3: fixed)
    std::array<Vec3, 2> normal{};
    Vec3 apply(Vec3 d) const {
        if (n >= 3) return Vec3{};
        for (int i = 0; i < n; ++i) d -= dot(d, normal[static_cast<std::size_t>(i)]) * normal[static_cast<std::size_t>(i)];
        return d;
    }
    void add(const Vec3& nrm) {
        if (n >= 3) return;
        Vec3 v = nrm;
        for (int i = 0; i < n; ++i) v -= dot(v, normal[static_cast<std::size_t>(i)]) * normal[static_cast<std::size_t>(i)];
        const scalar m = mag(v);
        if (m < 1e-6) return;  // the same plane again
        if (n == 2) {
            n = 3;
            return;
        }
        normal[static_cast<std::size_t>(n++)] = v / m;
    }
};

bool slides(const std::string& type) { return type == "symmetryPlane" || type == "symmetry" || type == "empty" || type == "wedge"; }

}  // namespace

void snap(PolyMesh& mesh, const Settings& s, const std::vector<label>& surface_patches, std::ostream& log, SnapReport& report) {
    const SnapControls& c = s.snap_controls;
    const label np = mesh.n_points();
    // Edges (point pairs) as a neighbour list.
    const auto edges = mesh_edges(mesh);
    std::vector<label> offs(static_cast<std::size_t>(np) + 1, 0), nbr(2 * edges.size());
    for (const auto& [a, b] : edges) ++offs[static_cast<std::size_t>(a) + 1], ++offs[static_cast<std::size_t>(b) + 1];
    for (std::size_t i = 0; i < static_cast<std::size_t>(np); ++i) offs[i + 1] += offs[i];
    {
        std::vector<label> fill(offs.begin(), offs.end() - 1);
        for (const auto& [a, b] : edges) {
            nbr[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
            nbr[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
        }
    }
    // Boundary points: surface points (free to snap), constrained ones.
    std::vector<char> on_surface(static_cast<std::size_t>(np), 0), boundary(static_cast<std::size_t>(np), 0);
    std::vector<Constraint> constraint(static_cast<std::size_t>(np));
    std::vector<scalar> snap_dist(static_cast<std::size_t>(np), 0);
    const auto P0 = mesh.points();
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        const bool surface = std::find(surface_patches.begin(), surface_patches.end(), static_cast<label>(p)) != surface_patches.end();
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            const auto pts = mesh.face(f);
            const Vec3 n = mesh.face_areas()[static_cast<std::size_t>(f)] / mesh.face_mag_areas()[static_cast<std::size_t>(f)];
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const std::size_t q = static_cast<std::size_t>(pts[i]);
                boundary[q] = 1;
                if (surface) {
                    on_surface[q] = 1;
                } else if (slides(patch.type)) {
                    constraint[q].add(n);
                } else if (!patch.is_coupled()) {
                    constraint[q].n = 3;
                }
            }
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
                const std::size_t n_swept = swept.size();
                for (std::size_t i = 0; i < n_swept; ++i) activate_neighbours(static_cast<std::size_t>(swept[i]));
            }
        }
        // Move, scaling the displacement down where faces fail the quality checks.
        std::vector<scalar> scale(static_cast<std::size_t>(np), 1);
        std::vector<label> movers;
        for (std::size_t q = 0; q < static_cast<std::size_t>(np); ++q) {
            if (dot(disp[q], disp[q]) > 0) movers.push_back(static_cast<label>(q));
        }
        // The faces whose quality can change: those of the cells with a moving point.
        std::vector<char> affected(static_cast<std::size_t>(mesh.n_faces()), 0);
        {
            std::vector<char> moving_cell(static_cast<std::size_t>(mesh.n_cells()), 0);
            for (label f = 0; f < mesh.n_faces(); ++f) {
                bool moves = false;
                for (const label p : mesh.face(f)) moves = moves || dot(disp[static_cast<std::size_t>(p)], disp[static_cast<std::size_t>(p)]) > 0;
                if (!moves) continue;
                moving_cell[static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)])] = 1;
                if (f < mesh.n_internal_faces()) moving_cell[static_cast<std::size_t>(mesh.neighbour()[static_cast<std::size_t>(f)])] = 1;
            }
            const auto co = mesh.cell_face_offsets();
            const auto cl = mesh.cell_face_labels();
            for (std::size_t cell = 0; cell < moving_cell.size(); ++cell) {
                if (!moving_cell[cell]) continue;
                for (label k = co[cell]; k < co[cell + 1]; ++k) affected[static_cast<std::size_t>(cl[static_cast<std::size_t>(k)])] = 1;
            }
        }
        std::vector<Vec3> moved(base.size());
        const int max_tries = c.n_relax_iter + 4;
        for (int attempt = 0; attempt <= max_tries; ++attempt) {
            scalar smin = 1, smax = 0;
            for (std::size_t q = 0; q < moved.size(); ++q) {
                moved[q] = base[q] + scale[q] * disp[q];
                smin = std::min(smin, scale[q]);
                smax = std::max(smax, scale[q]);
            }
            mesh.move_points(moved);
            errors = faces_in_error(mesh, s.quality, &affected);
            // Faces that were bad before snapping do not stop it.
            std::vector<label> new_errors;
            std::set_difference(errors.faces.begin(), errors.faces.end(), initial_errors.begin(), initial_errors.end(), std::back_inserter(new_errors));
            log << "Moving mesh using displacement scaling : min:" << smin << "  max:" << smax << "\n";
            if (new_errors.empty()) {
                log << "Successfully moved mesh\n";
                break;
            }
            log << "Checking faces in error :\n" << format_faces_in_error(errors, s.quality);
            if (attempt == max_tries) {
                log << "warning: " << new_errors.size() << " faces still fail the quality checks; their cells' points are left where they were\n";
                const auto cfo = mesh.cell_face_offsets();
                const auto cfl = mesh.cell_face_labels();
                auto keep_cell = [&](label cell) {
                    for (label k = cfo[static_cast<std::size_t>(cell)]; k < cfo[static_cast<std::size_t>(cell) + 1]; ++k) {
                        for (const label p : mesh.face(cfl[static_cast<std::size_t>(k)])) moved[static_cast<std::size_t>(p)] = base[static_cast<std::size_t>(p)];
                    }
                };
                for (const label f : new_errors) {
                    keep_cell(mesh.owner()[static_cast<std::size_t>(f)]);
                    if (f < mesh.n_internal_faces()) keep_cell(mesh.neighbour()[static_cast<std::size_t>(f)]);
                }
                mesh.move_points(moved);
                break;
            }
            const scalar factor = attempt + 1 >= c.n_relax_iter ? 0 : s.quality.error_reduction;
            if (factor == 0) log << "Displacement scaling for error reduction set to 0.\n";
            // The points of the cells on either side of each failing face (a face's checks see its
            // cells' centres, which all their points move).
            std::vector<char> hit(static_cast<std::size_t>(np), 0);
            const auto cfo = mesh.cell_face_offsets();
            const auto cfl = mesh.cell_face_labels();
            auto hit_cell = [&](label cell) {
                for (label k = cfo[static_cast<std::size_t>(cell)]; k < cfo[static_cast<std::size_t>(cell) + 1]; ++k) {
                    for (const label p : mesh.face(cfl[static_cast<std::size_t>(k)])) hit[static_cast<std::size_t>(p)] = 1;
                }
            };
            for (const label f : new_errors) {
                hit_cell(mesh.owner()[static_cast<std::size_t>(f)]);
                if (f < mesh.n_internal_faces()) hit_cell(mesh.neighbour()[static_cast<std::size_t>(f)]);
            }
            for (std::size_t q = 0; q < hit.size(); ++q) {
                if (hit[q]) scale[q] *= factor;
            }
            // Smooth the scale (never raising it) so the reduction spreads over a few cells; only
            // where points move does it matter.
            for (int k = 0; k < s.quality.n_smooth_scale; ++k) {
                std::vector<scalar> sm(scale);
                for (const label qq : movers) {
                    const std::size_t q = static_cast<std::size_t>(qq);
                    scalar sum = 0;
                    for (label j = offs[q]; j < offs[q + 1]; ++j) sum += scale[static_cast<std::size_t>(nbr[static_cast<std::size_t>(j)])];
                    const label n = offs[q + 1] - offs[q];
                    if (n > 0) sm[q] = std::min(scale[q], 0.5 * (scale[q] + sum / static_cast<scalar>(n)));
                }
                scale = std::move(sm);
            }
        }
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
}

}  // namespace froude::snappy
