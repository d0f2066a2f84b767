#include "froude/core/motion/mesh_motion.hpp"

#include <algorithm>

#include "froude/core/io/case.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// The cells of the named cellZone; InputError at `where` listing the zones otherwise.
std::vector<label> zone_cells(const PolyMesh& mesh, const std::string& name, const Entry& where) {
    std::string names;
    for (const Zone& z : mesh.cell_zones()) {
        if (z.name == name) return z.items;
        names += (names.empty() ? "" : " ") + z.name;
    }
    where.fail("no cellZone '" + name + "' in constant/polyMesh/cellZones",
               names.empty() ? std::string("a cellZone (the mesh has none: name the blocks in blockMeshDict)") : "one of: " + names);
}

MeshMotion::MovingZone make_zone(const PolyMesh& mesh, std::string name, std::vector<label> cells, const Dict& motion_dict) {
    return MeshMotion::rigid_zone(mesh, std::move(name), std::move(cells), motion_dict.get<std::string>("solidBodyMotionFunction"),
                                  make_solid_body_motion(motion_dict));
}

/// A rigid zone must not share points with cells outside it (they would be dragged along and deform).
void check_separate(const PolyMesh& mesh, const MeshMotion::MovingZone& z, const Entry& where) {
    if (const label p = MeshMotion::shared_point(mesh, z); p >= 0) {
        where.fail("cellZone '" + z.name + "' shares point " + std::to_string(p) + " with cells outside it: a zone in solid-body motion would drag them along",
                   "a zone separated from the rest of the mesh (an overset component grid)");
    }
}

}  // namespace

std::unique_ptr<MeshMotion> MeshMotion::from_case(Case& cs, const PolyMesh& mesh) {
    if (!cs.has_file("constant/dynamicMeshDict")) return nullptr;
    return from_dict(cs.dict("constant/dynamicMeshDict"), mesh);
}

std::unique_ptr<MeshMotion> MeshMotion::from_dict(const Dict& dm, const PolyMesh& mesh) {
    const std::string type = dm.get_choice_or("dynamicFvMesh", {"staticFvMesh", "dynamicMotionSolverFvMesh", "dynamicOversetFvMesh"}, "staticFvMesh");
    if (type == "staticFvMesh") return nullptr;
    for (const char* k : {"motionSolverLibs", "motionSolver"}) (void)dm.find(k);
    const Entry* solver_entry = dm.find("solver");
    if (!solver_entry) solver_entry = dm.find("motionSolver");
    if (!solver_entry && type == "dynamicOversetFvMesh") return nullptr;  // static component grids
    if (!solver_entry) dm.fail("dynamicFvMesh " + type + " needs a motion solver", "solver multiSolidBodyMotionSolver; or solver solidBody;");
    const std::string solver = solver_entry->get<std::string>();
    std::vector<MovingZone> zones;
    if (solver == "displacementLaplacian") {
        // OpenFOAM's static overset cylinder: a Laplacian solver with zero displacement moves nothing.
        dm.mark_all_read();
        return nullptr;
    } else if (solver == "multiSolidBodyMotionSolver") {
        const Dict& coeffs = dm.sub("multiSolidBodyMotionSolverCoeffs");
        for (std::size_t i = 0; i < coeffs.size(); ++i) {
            const Entry& e = coeffs.entry(i);
            if (!e.is_dict()) continue;
            zones.push_back(make_zone(mesh, e.key(), zone_cells(mesh, e.key(), e), e.dict()));
            check_separate(mesh, zones.back(), e);
        }
        if (zones.empty()) coeffs.fail("no moving zone", "<cellZone> { solidBodyMotionFunction rotatingMotion; ... }");
    } else if (solver == "solidBody") {
        const Dict* c = dm.sub_or_null("solidBodyCoeffs");
        const Dict& coeffs = c ? *c : dm;
        if (const Entry* zone = coeffs.find("cellZone")) {
            const std::string name = zone->get<std::string>();
            zones.push_back(make_zone(mesh, name, zone_cells(mesh, name, *zone), coeffs));
            check_separate(mesh, zones.back(), *zone);
        } else {
            std::vector<label> all(static_cast<std::size_t>(mesh.n_cells()));
            for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<label>(k);
            zones.push_back(make_zone(mesh, "", std::move(all), coeffs));
        }
    } else {
        solver_entry->fail("motion solver '" + solver + "' is not available here" +
                               (solver == "rigidBodyMotion" ? std::string(": bodies move meshes in the flow solver (flow)") : std::string()),
                           "multiSolidBodyMotionSolver, solidBody, displacementLaplacian (static)");
    }
    return std::make_unique<MeshMotion>(mesh, std::move(zones));
}

MeshMotion::MovingZone MeshMotion::rigid_zone(const PolyMesh& mesh, std::string name, std::vector<label> cells, std::string function,
                                              std::unique_ptr<SolidBodyMotion> motion) {
    MovingZone z;
    z.name = std::move(name);
    z.function = std::move(function);
    z.motion = std::move(motion);
    z.cells = std::move(cells);
    std::sort(z.cells.begin(), z.cells.end());
    const auto cf_off = mesh.cell_face_offsets();
    const auto cf = mesh.cell_face_labels();
    for (const label c : z.cells) {
        for (label i = cf_off[static_cast<std::size_t>(c)]; i < cf_off[static_cast<std::size_t>(c) + 1]; ++i) {
            z.faces.push_back(cf[static_cast<std::size_t>(i)]);
        }
    }
    std::sort(z.faces.begin(), z.faces.end());
    z.faces.erase(std::unique(z.faces.begin(), z.faces.end()), z.faces.end());
    for (const label f : z.faces)
        for (const label p : mesh.face(f)) z.points.push_back(p);
    std::sort(z.points.begin(), z.points.end());
    z.points.erase(std::unique(z.points.begin(), z.points.end()), z.points.end());
    return z;
}

label MeshMotion::shared_point(const PolyMesh& mesh, const MovingZone& z) {
    if (static_cast<label>(z.cells.size()) == mesh.n_cells()) return -1;
    std::vector<char> in_zone(static_cast<std::size_t>(mesh.n_cells()), 0), moving(static_cast<std::size_t>(mesh.n_points()), 0);
    for (const label c : z.cells) in_zone[static_cast<std::size_t>(c)] = 1;
    for (const label p : z.points) moving[static_cast<std::size_t>(p)] = 1;
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const bool own_in = in_zone[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] != 0;
        const bool nei_in = f < mesh.n_internal_faces() && in_zone[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])] != 0;
        if (own_in || nei_in) continue;
        for (const label p : mesh.face(f)) {
            if (moving[static_cast<std::size_t>(p)]) return p;
        }
    }
    return -1;
}

MeshMotion::MeshMotion(const PolyMesh& mesh, std::vector<MovingZone> zones)
    : points0_(mesh.points().begin(), mesh.points().end()), zones_(std::move(zones)) {}

void MeshMotion::move(PolyMesh& mesh, scalar t) const {
    std::vector<Vec3> x(mesh.points().begin(), mesh.points().end());
    for (const MovingZone& z : zones_) {
        const RigidPose pose = z.motion->pose(t);
        for (const label p : z.points) x[static_cast<std::size_t>(p)] = pose.place(points0_[static_cast<std::size_t>(p)]);
    }
    mesh.move_points(std::move(x));
}

MeshFaceMotion MeshMotion::face_motion(const PolyMesh& mesh, scalar t) const {
    MeshFaceMotion m;
    m.flux.assign(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    m.velocity.assign(static_cast<std::size_t>(mesh.n_faces()), Vec3{});
    const auto X = mesh.points();
    for (const MovingZone& z : zones_) {
        const RigidPose pose = z.motion->pose(t);
        for (const label f : z.faces) {
            const auto pts = mesh.face(f);
            const std::size_t n = pts.size();
            const auto fi = static_cast<std::size_t>(f);
            m.velocity[fi] = pose.velocity(mesh.face_centres()[fi]);
            // The triangles of PolyMesh::compute_geometry: one for a triangle, else (p_i, p_i+1, point average).
            if (n == 3) {
                m.flux[fi] = dot(m.velocity[fi], mesh.face_areas()[fi]);
                continue;
            }
            Vec3 est{};
            for (const label p : pts) est += X[static_cast<std::size_t>(p)];
            est /= static_cast<scalar>(n);
            scalar flux = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const Vec3& p0 = X[static_cast<std::size_t>(pts[i])];
                const Vec3& p1 = X[static_cast<std::size_t>(pts[(i + 1) % n])];
                flux += dot(pose.velocity((p0 + p1 + est) * (1.0 / 3.0)), 0.5 * cross(p1 - p0, est - p0));
            }
            m.flux[fi] = flux;
        }
    }
    return m;
}

std::vector<std::string> MeshMotion::summary() const {
    std::vector<std::string> lines;
    for (const MovingZone& z : zones_) {
        const std::string what = !z.description.empty() ? z.description : z.name.empty() ? std::string("the whole mesh") : "cellZone " + z.name;
        lines.push_back("Mesh motion: " + what + " (" +
                        std::to_string(z.cells.size()) + " cells, " + std::to_string(z.points.size()) + " points) " + z.function);
    }
    return lines;
}

}  // namespace froude
