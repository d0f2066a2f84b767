#include "froude/ship/body_mesh_motion.hpp"

#include <algorithm>
#include <cstdio>

#include "froude/core/io/writer.hpp"
#include "froude/core/output/force_function_objects.hpp"
#include "froude/core/util/error.hpp"
#include "froude/ship/motion_state_io.hpp"
#include "froude/ship/sixdof_input.hpp"
#include "froude/sixdof/state_record.hpp"

namespace froude::ship {

namespace {

const Dict& coefficients(const Dict& dm) { return dm.contains("rigidBodyMotionCoeffs") ? dm.sub("rigidBodyMotionCoeffs") : dm; }

/// The connected piece of the mesh (cells joined by internal faces) of every cell, numbered from 0.
std::vector<label> mesh_pieces(const PolyMesh& mesh) {
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    const auto offsets = mesh.cell_face_offsets(), faces = mesh.cell_face_labels();
    const auto own = mesh.owner(), nei = mesh.neighbour();
    std::vector<label> piece(n, -1), stack;
    label count = 0;
    for (std::size_t start = 0; start < n; ++start) {
        if (piece[start] >= 0) continue;
        piece[start] = count;
        stack.push_back(static_cast<label>(start));
        while (!stack.empty()) {
            const auto c = static_cast<std::size_t>(stack.back());
            stack.pop_back();
            for (label k = offsets[c]; k < offsets[c + 1]; ++k) {
                const label f = faces[static_cast<std::size_t>(k)];
                if (f >= mesh.n_internal_faces()) continue;
                const auto fi = static_cast<std::size_t>(f);
                const auto other = static_cast<std::size_t>(own[fi] == static_cast<label>(c) ? nei[fi] : own[fi]);
                if (piece[other] >= 0) continue;
                piece[other] = count;
                stack.push_back(static_cast<label>(other));
            }
        }
        ++count;
    }
    return piece;
}

Vec3 to_froude(const sixdof::Vec3& v) { return {v[0], v[1], v[2]}; }

std::string vec_text(const Vec3& v) {
    return "(" + format_scalar(v.x(), 6) + " " + format_scalar(v.y(), 6) + " " + format_scalar(v.z(), 6) + ")";
}

}  // namespace

bool BodyMeshMotion::requested(Case& cs) {
    if (!cs.has_file("constant/dynamicMeshDict")) return false;
    const Dict& dm = cs.dict("constant/dynamicMeshDict");
    for (const char* key : {"motionSolver", "solver"}) {
        const Entry* e = dm.find(key);
        if (e && !e->is_dict() && e->get<std::string>() == "rigidBodyMotion") return true;
    }
    return false;
}

BodyMeshMotion::BodyMeshMotion(Case& cs, const PolyMesh& mesh, const std::string& start_time, scalar t0, Log& log, Density density) : log_(log) {
    const Dict& dm = cs.dict("constant/dynamicMeshDict");
    (void)dm.get_choice("dynamicFvMesh", {"dynamicMotionSolverFvMesh", "dynamicOversetFvMesh"});
    if (const Entry* s = dm.find("solver"); s && !s->is_dict()) s->mark_read();  // `solver rigidBodyMotion;`, the overset spelling
    sixdof::Vec3 g = sixdof::Vec3::Zero();
    if (cs.has_file("constant/g")) {
        const Dict& gd = cs.dict("constant/g");
        if (const Entry* e = gd.find("dimensions")) e->mark_read();
        const Vec3 v = gd.get<Vec3>("value");
        g = {v[0], v[1], v[2]};
    }
    RigidBodyMotionInput in = read_rigid_body_motion(dm, g);
    const Dict& coeffs = coefficients(dm);
    report_ = coeffs.get_or<bool>("report", false);
    if (density == Density::kinematic) {
        // A kinematic flow solver (p/rho, nu): OpenFOAM's incompressible key for the density.
        if (const Entry* r = coeffs.find("rho"); r && r->get<std::string>() != "rhoInf") {
            r->fail("a kinematic flow solver needs the density as a value", "rho rhoInf; rhoInf <density>;");
        }
        rho_ = coeffs.get<scalar>("rhoInf");
        if (!(rho_ > 0)) coeffs.at("rhoInf").fail("rhoInf must be positive", "the fluid's density, e.g. 1000");
    } else if (const Entry* r = coeffs.find("rho"); r && r->get<std::string>() != "rho") {
        // A solver with a density field takes it (OpenFOAM's `rho rho;`), never a constant.
        r->fail("a two-phase solver integrates its forces with its density field", "rho rho; (or no rho entry)");
    } else if (const Entry* ri = coeffs.find("rhoInf")) {
        ri->mark_read();  // OpenFOAM's dictionaries carry it for other solvers; unused with the field
    }
    const std::vector<std::string> restraint_names = in.restraint_names;
    motion_ = std::make_unique<sixdof::RigidBodyMotion>(std::move(in.tree), std::move(in.integrator),
                                                        sixdof::MotionControls{in.acceleration_relaxation, 1});
    for (auto& r : in.restraints) motion_->add_restraint(std::move(r));

    // The zones: the piece of mesh holding each body's patches, at the reference state.
    const std::vector<label> piece = mesh_pieces(mesh);
    std::vector<std::string> piece_owner(static_cast<std::size_t>(*std::max_element(piece.begin(), piece.end()) + 1));
    std::vector<MeshMotion::MovingZone> zones;
    const Dict& bodies_dict = coeffs.sub("bodies");
    const sixdof::BodyTree& tree = motion_->tree();
    for (int b = 0; b < tree.n_bodies(); ++b) {
        const auto& body = tree.bodies()[static_cast<std::size_t>(b)];
        if (body.patches.empty()) continue;
        const Dict* bd = bodies_dict.sub_or_null(body.name);
        const Entry& where = bd ? bd->at("patches") : bodies_dict.at(body.name);
        MovingBody mb;
        mb.body = b;
        label my_piece = -1;
        for (const std::string& name : body.patches) {
            const label p = mesh.find_patch(name);
            if (p < 0) where.fail("body '" + body.name + "': no patch '" + name + "' in constant/polyMesh/boundary", "the body's wall patches");
            const Patch& patch = mesh.patches()[static_cast<std::size_t>(p)];
            mb.patches.push_back(static_cast<std::size_t>(p));
            if (patch.size == 0) continue;
            const label here = piece[static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(patch.start)])];
            if (my_piece >= 0 && here != my_piece) {
                where.fail("body '" + body.name + "': its patches lie in separate pieces of the mesh", "the patches of one component grid");
            }
            my_piece = here;
        }
        if (my_piece < 0) continue;  // patches with no faces here
        std::string& owner = piece_owner[static_cast<std::size_t>(my_piece)];
        if (!owner.empty()) {
            where.fail("bodies '" + owner + "' and '" + body.name + "' would move the same piece of mesh",
                       "a component grid of its own for each moving body (an overset mesh)");
        }
        owner = body.name;
        std::vector<label> cells;
        for (std::size_t c = 0; c < piece.size(); ++c)
            if (piece[c] == my_piece) cells.push_back(static_cast<label>(c));
        auto pose = std::make_unique<SetPoseMotion>();
        mb.zone_pose = pose.get();
        const bool whole = cells.size() == piece.size();
        zones.push_back(MeshMotion::rigid_zone(mesh, body.name, std::move(cells), "rigidBodyMotion", std::move(pose)));
        zones.back().description = (whole ? "the whole mesh, body " : "the piece of mesh of body ") + body.name;
        if (const label shared = MeshMotion::shared_point(mesh, zones.back()); shared >= 0) {
            where.fail("body '" + body.name + "': its piece of mesh shares point " + std::to_string(shared) + " with the rest",
                       "a component grid separated from the background (an overset mesh)");
        }
        mb.reference = motion_->motion(b);  // the constructor's state: the reference state
        const std::size_t n_patches = mb.patches.size();
        const auto dir = cs.root() / "postProcessing" / "rigidBodyMotion" / start_time;
        std::filesystem::create_directories(dir);
        mb.history = std::make_unique<std::ofstream>(dir / (body.name + ".dat"));
        *mb.history << "# Rigid-body motion of " << body.name << " (fluid wrench: relaxed, about the centre of mass)\n"
                    << "# Time\tcentre of mass (x y z)\tvelocity (x y z)\tangular velocity (x y z)\tfluid force (x y z)\tfluid moment (x y z)\n";
        bodies_.push_back(std::move(mb));
        summary_.push_back("Rigid-body motion: body " + body.name + " moves " +
                           (whole ? std::string("the whole mesh") : std::to_string(zones.back().cells.size()) + " cells") +
                           " (" + std::to_string(n_patches) + " patch" + (n_patches == 1 ? "" : "es") + ")");
    }
    if (bodies_.empty()) coeffs.at("bodies").fail("no body has patches in this mesh: nothing would move", "patches (<wall patch>); in a body");
    for (const std::string& r : restraint_names) summary_.push_back("    restraint " + r);
    mesh_motion_ = std::make_unique<MeshMotion>(mesh, std::move(zones));

    // Where the bodies stand at the start.
    const auto times = cs.times();
    const bool first_time = times.empty() || times.front().second == start_time;
    if (cs.has_file(start_time + "/uniform/rigidBodyMotionState") || !first_time) {
        const MotionStateFile saved = read_motion_state(cs, start_time);
        sixdof::State s = sixdof::from_record(tree, saved.bodies);
        std::vector<sixdof::Wrench> fluid(static_cast<std::size_t>(tree.n_bodies()));
        for (const auto& [name, w] : saved.fluid_wrenches) {
            const auto b = static_cast<std::size_t>(tree.body_index(name));
            fluid[b].force = {w[0], w[1], w[2]};
            fluid[b].moment = {w[3], w[4], w[5]};
        }
        motion_->resume(std::move(s), std::move(fluid));
        summary_.push_back("    continuing from " + saved.path);
    } else {
        sixdof::State s = tree.reference_state();
        s.t = t0;
        motion_->initialise(std::move(s));
    }
    pose_zones();
}

void BodyMeshMotion::pose_zones() {
    for (const MovingBody& mb : bodies_) {
        const sixdof::BodyMotion m = motion_->motion(mb.body);
        // x = R_rel (x_ref - origin_ref) + origin: the mesh point's body coordinates are those it has at the reference.
        const sixdof::Mat3 R = m.R * mb.reference.R.transpose();
        const sixdof::Vec3 c = m.origin - R * mb.reference.origin;
        RigidPose pose;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) pose.R.c[static_cast<std::size_t>(3 * i + j)] = R(i, j);
        pose.c = to_froude(c);
        pose.omega = to_froude(m.omega);
        pose.c_dot = to_froude(m.velocity_at(c));
        mb.zone_pose->set(pose);
    }
}

void BodyMeshMotion::step(scalar dt, const TurbulenceModel& turbulence, const VolField<scalar>& p, const VolField<scalar>* rho) {
    // The flow of the last step on the mesh as it stands: the bodies at the step's start.
    std::vector<sixdof::Wrench> fluid;
    for (const MovingBody& mb : bodies_) {
        const Vec3 centre = to_froude(motion_->motion(mb.body).centre_of_mass);
        const PatchForces f = rho ? patch_forces(turbulence, p, mb.patches, *rho, 0.0, centre) : patch_forces(turbulence, p, mb.patches, rho_, 0.0, centre);
        const Vec3 F = f.total(), M = f.moment();
        fluid.push_back({sixdof::Vec3(F.x(), F.y(), F.z()), sixdof::Vec3(M.x(), M.y(), M.z())});
    }
    motion_->predict(dt);
    for (std::size_t i = 0; i < bodies_.size(); ++i) motion_->set_fluid_wrench(bodies_[i].body, fluid[i]);
    motion_->correct();
    pose_zones();
    record();
    if (report_) report();
}

void BodyMeshMotion::record() {
    char buf[32];
    auto put = [&](std::ofstream& out, const sixdof::Vec3& v) {
        for (int i = 0; i < 3; ++i) {
            std::snprintf(buf, sizeof buf, " %.12e", v[i]);
            out << buf;
        }
        out << '\t';
    };
    for (MovingBody& mb : bodies_) {
        const sixdof::BodyMotion m = motion_->motion(mb.body);
        const sixdof::Wrench& w = motion_->fluid_wrench(mb.body);
        std::ofstream& out = *mb.history;
        std::snprintf(buf, sizeof buf, "%.10g\t", motion_->state().t);
        out << buf;
        put(out, m.centre_of_mass);
        put(out, m.velocity);
        put(out, m.omega);
        put(out, w.force);
        put(out, w.moment);
        out << '\n' << std::flush;
    }
}

void BodyMeshMotion::report() {
    for (const MovingBody& mb : bodies_) {
        const sixdof::BodyMotion m = motion_->motion(mb.body);
        const sixdof::Wrench& w = motion_->fluid_wrench(mb.body);
        log_.line("Rigid-body motion of the " + motion_->tree().bodies()[static_cast<std::size_t>(mb.body)].name);
        log_.line("    Centre of mass: " + vec_text(to_froude(m.centre_of_mass)));
        log_.line("    Linear velocity: " + vec_text(to_froude(m.velocity)));
        log_.line("    Angular velocity: " + vec_text(to_froude(m.omega)));
        log_.line("    Fluid force: " + vec_text(to_froude(w.force)) + "  moment: " + vec_text(to_froude(w.moment)));
    }
}

void BodyMeshMotion::write(const std::filesystem::path& time_dir, const std::string& time_name) const {
    MotionStateFile s;
    s.bodies = sixdof::to_record(motion_->tree(), motion_->state());
    for (int b = 0; b < motion_->tree().n_bodies(); ++b) {
        const sixdof::Wrench& w = motion_->fluid_wrench(b);
        s.fluid_wrenches.emplace_back(motion_->tree().bodies()[static_cast<std::size_t>(b)].name,
                                      std::vector<double>{w.force[0], w.force[1], w.force[2], w.moment[0], w.moment[1], w.moment[2]});
    }
    write_motion_state(time_dir, time_name, s);
}

std::vector<std::string> BodyMeshMotion::summary() const { return summary_; }

}  // namespace froude::ship
