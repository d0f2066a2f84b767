#include "layers.hpp"

#include <algorithm>
#include <iomanip>

#include "froude/core/mesh/layer_extrusion.hpp"
#include "froude/core/mesh/motion_quality.hpp"
#include "layer_patch.hpp"
#include "layer_shrink.hpp"
#include "mesh_motion.hpp"

namespace froude::snappy {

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
    if (!c.specification.empty()) log << "Layer thickness specified as " << c.specification << ".\n";
    const std::vector<char> layer_patch = layer_flags(mesh, spec);
    simplify_patches(mesh, layer_patch, c.feature_angle, 90, s.quality, log);
    log << "\n";
    const std::size_t np = static_cast<std::size_t>(mesh.n_points());
    const LayerPatch lp = make_layer_patch(mesh, layer_patch);
    const std::size_t nl = lp.points.size();
    const scalar scale = c.relative_sizes ? cell_size : 1;
    if (lp.faces.empty()) {
        log << "No patch asks for layers: no layers added\n";
        return;
    }

    PointExtrusion plan = plan_extrusion(mesh, lp, spec, c, scale, log);
    std::vector<char>& stopped = plan.stopped;
    const std::vector<Vec3>& dir = plan.dir;
    const WallFronts fronts = wall_fronts(mesh, lp, layer_patch, c, plan.total, log);
    const std::vector<Vec3> P0(mesh.points().begin(), mesh.points().end());
    {
        std::vector<std::pair<scalar, scalar>> sums(mesh.patches().size(), {0, 0});
        std::vector<label> counts(mesh.patches().size(), 0);
        for (std::size_t f = 0; f < lp.faces.size(); ++f) {
            scalar t = 0;
            const auto pts = mesh.face(lp.faces[f]);
            for (const label q : pts) t += plan.total[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])];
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

    std::vector<char> extrudes(lp.faces.size(), 0);
    // The shrinking, layer insertion and check, until no layer cell fails.
    const FacesInError initial = faces_in_error(mesh, s.quality);
    LayeredMesh result;
    for (int iter = 0;; ++iter) {
        const bool last = iter + 1 >= std::max(1, c.n_layer_iter);
        const MotionQualityLimits& limits = iter >= c.n_relaxed_iter ? s.relaxed_quality : s.quality;
        log << "Layer addition iteration " << iter << "\n--------------------------\n";
        const std::vector<scalar> t = taper_thickness(mesh, lp, plan, c.n_smooth_thickness, extrudes);
        // The wall moves by the thickness along the direction, the mesh round it with it.
        const std::vector<Vec3> dir_now = end_directions(mesh, lp, fronts.nbrs, P0, dir, stopped, extrudes);
        std::vector<Vec3> wall_disp(nl);
        for (std::size_t i = 0; i < nl; ++i) wall_disp[i] = stopped[i] ? Vec3{} : t[i] * dir_now[i];
        const std::vector<Vec3> disp = shrink_displacement(lp, fronts, wall_disp, t, c.n_smooth_normals);
        move_with_quality(mesh, P0, disp, fronts.nbrs, limits, c.n_relax_iter, initial.faces, log);
        // Layers where the points moved far enough.
        const std::vector<Vec3> P(mesh.points().begin(), mesh.points().end());
        label thin = 0;
        for (std::size_t i = 0; i < nl; ++i) {
            const std::size_t q = static_cast<std::size_t>(lp.points[i]);
            if (!stopped[i] && dot(P[q] - P0[q], dir_now[i]) < plan.min_thick[i]) {
                ++thin;  // the quality checks held it back: no layers there next time
                stopped[i] = 1;
            }
        }
        log << "Points the mesh could not move by minThickness: " << thin << "\n";
        settle_extrusion(mesh, lp, stopped, extrudes);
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
            x.point_layers[q] = plan.n_req[i];
            x.expansion[q] = plan.ratio[i];
        }
        result = LayeredMesh{};  // the last try's mesh goes before the next is built (peak memory)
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
        log << "Checking mesh with layer ...\nChecking faces in error :\n" << format_faces_in_error(errors, limits);
        // The layer faces under failing cells stop extruding.
        std::vector<char> remove(lp.faces.size(), 0);
        label removed = 0;
        auto stop_under = [&](label cell) {
            label f = result.layer_face[static_cast<std::size_t>(cell)];
            if (f < 0 && cell < mesh.n_cells()) f = wrapped_face_of[static_cast<std::size_t>(cell)];
            if (f < 0) return;
            const std::size_t i = static_cast<std::size_t>(lp.face_index[static_cast<std::size_t>(f)]);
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
                w += plan.requested[static_cast<std::size_t>(lp.local[static_cast<std::size_t>(q)])];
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
