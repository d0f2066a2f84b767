#include "mesh_motion.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "froude/core/mesh/patch_face_merge.hpp"

namespace froude::snappy {

PointNeighbours::PointNeighbours(const PolyMesh& mesh) {
    const auto edges = mesh_edges(mesh);
    const std::size_t np = static_cast<std::size_t>(mesh.n_points());
    offsets.assign(np + 1, 0);
    labels.resize(2 * edges.size());
    for (const auto& [a, b] : edges) ++offsets[static_cast<std::size_t>(a) + 1], ++offsets[static_cast<std::size_t>(b) + 1];
    for (std::size_t i = 0; i < np; ++i) offsets[i + 1] += offsets[i];
    std::vector<label> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& [a, b] : edges) {
        labels[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
        labels[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
    }
}

Vec3 Constraint::project(Vec3 d) const {
    if (n >= 3) return Vec3{};
    for (int i = 0; i < n; ++i) d -= dot(d, normal[static_cast<std::size_t>(i)]) * normal[static_cast<std::size_t>(i)];
    return d;
}

void Constraint::add(const Vec3& nrm) {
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

bool slides(const std::string& type) { return type == "symmetryPlane" || type == "symmetry" || type == "empty" || type == "wedge"; }

std::vector<Constraint> boundary_constraints(const PolyMesh& mesh, const std::vector<char>& free_patch) {
    std::vector<Constraint> constraint(static_cast<std::size_t>(mesh.n_points()));
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (free_patch[p] || patch.is_coupled()) continue;
        const bool slide = slides(patch.type);
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            const Vec3 n = mesh.face_areas()[static_cast<std::size_t>(f)] / mesh.face_mag_areas()[static_cast<std::size_t>(f)];
            for (const label q : mesh.face(f)) {
                if (slide) constraint[static_cast<std::size_t>(q)].add(n);
                else constraint[static_cast<std::size_t>(q)].n = 3;
            }
        }
    }
    return constraint;
}

namespace {

/// Flags the points of `cell`.
void flag_cell_points(const PolyMesh& mesh, label cell, std::vector<char>& flag) {
    const auto cfo = mesh.cell_face_offsets();
    const auto cfl = mesh.cell_face_labels();
    for (label k = cfo[static_cast<std::size_t>(cell)]; k < cfo[static_cast<std::size_t>(cell) + 1]; ++k) {
        for (const label p : mesh.face(cfl[static_cast<std::size_t>(k)])) flag[static_cast<std::size_t>(p)] = 1;
    }
}

/// Flags the points of the cells on either side of each face in `faces` (a face's checks see
/// its cells' centres, which all their points move).
std::vector<char> points_of_faces_cells(const PolyMesh& mesh, const std::vector<label>& faces) {
    std::vector<char> hit(static_cast<std::size_t>(mesh.n_points()), 0);
    for (const label f : faces) {
        flag_cell_points(mesh, mesh.owner()[static_cast<std::size_t>(f)], hit);
        if (f < mesh.n_internal_faces()) flag_cell_points(mesh, mesh.neighbour()[static_cast<std::size_t>(f)], hit);
    }
    return hit;
}

}  // namespace

MoveResult move_with_quality(PolyMesh& mesh, std::span<const Vec3> base, std::span<const Vec3> disp, const PointNeighbours& nbrs,
                             const MotionQualityLimits& limits, int n_relax_iter, const std::vector<label>& initial_errors, std::ostream& log) {
    const std::size_t np = static_cast<std::size_t>(mesh.n_points());
    std::vector<scalar> scale(np, 1);
    std::vector<label> movers;
    for (std::size_t q = 0; q < np; ++q) {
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
    MoveResult r;
    std::vector<Vec3> moved(base.size());
    const int max_tries = n_relax_iter + 4;
    for (int attempt = 0; attempt <= max_tries; ++attempt) {
        scalar smin = 1, smax = 0;
        for (std::size_t q = 0; q < moved.size(); ++q) {
            moved[q] = base[q] + scale[q] * disp[q];
            smin = std::min(smin, scale[q]);
            smax = std::max(smax, scale[q]);
        }
        mesh.move_points(moved);
        r.errors = faces_in_error(mesh, limits, &affected);
        // Faces that were bad before the move do not stop it.
        std::vector<label> new_errors;
        std::set_difference(r.errors.faces.begin(), r.errors.faces.end(), initial_errors.begin(), initial_errors.end(), std::back_inserter(new_errors));
        log << "Moving mesh using displacement scaling : min:" << smin << "  max:" << smax << "\n";
        if (new_errors.empty()) {
            log << "Successfully moved mesh\n";
            break;
        }
        log << "Checking faces in error :\n" << format_faces_in_error(r.errors, limits);
        if (attempt == max_tries) {
            log << "warning: " << new_errors.size() << " faces still fail the quality checks; their cells' points are left where they were\n";
            const std::vector<char> keep = points_of_faces_cells(mesh, new_errors);
            for (std::size_t q = 0; q < np; ++q) {
                if (keep[q]) moved[q] = base[q];
            }
            mesh.move_points(moved);
            r.n_new_errors = static_cast<label>(new_errors.size());
            break;
        }
        const scalar factor = attempt + 1 >= n_relax_iter ? 0 : limits.error_reduction;
        if (factor == 0) log << "Displacement scaling for error reduction set to 0.\n";
        const std::vector<char> hit = points_of_faces_cells(mesh, new_errors);
        for (std::size_t q = 0; q < np; ++q) {
            if (hit[q]) scale[q] *= factor;
        }
        // Smooth the scale (never raising it) so the reduction spreads over a few cells; only
        // where points move does it matter.
        for (int k = 0; k < limits.n_smooth_scale; ++k) {
            std::vector<scalar> sm(scale);
            for (const label qq : movers) {
                const std::size_t q = static_cast<std::size_t>(qq);
                const auto nb = nbrs.of(q);
                if (nb.empty()) continue;
                scalar sum = 0;
                for (const label j : nb) sum += scale[static_cast<std::size_t>(j)];
                sm[q] = std::min(scale[q], 0.5 * (scale[q] + sum / static_cast<scalar>(nb.size())));
            }
            scale = std::move(sm);
        }
    }
    return r;
}

void simplify_patches(PolyMesh& mesh, const std::vector<char>& patches, scalar angle, scalar concave_angle, const MotionQualityLimits& limits, std::ostream& log) {
    const scalar cos_angle = std::cos(angle * std::numbers::pi / 180);
    log << "\nMerging all faces of a cell\n---------------------------\n    - which are on the same patch\n    - which make an angle < " << angle
        << " degrees (cos:" << cos_angle << ")\n    - as long as the resulting face doesn't become concave by more than " << concave_angle
        << " degrees\n";
    PatchFaceMergeReport r;
    mesh = merge_patch_faces(mesh, patches, cos_angle, std::cos(concave_angle * std::numbers::pi / 180), limits, r);
    log << "Merged " << r.merged_sets << " sets of faces (" << r.faces_removed << " faces fewer); " << r.undone << " sets left for the quality limits\n";
    PatchFaceMergeReport q;
    mesh = remove_straight_edge_points(mesh, cos_angle, limits, q);
    log << "Removed " << q.points_removed << " straight edge points (" << q.undone << " kept for the quality limits)\n";
}

}  // namespace froude::snappy
