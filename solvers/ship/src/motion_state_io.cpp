#include "froude/ship/motion_state_io.hpp"

#include <sstream>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude::ship {

namespace {

constexpr int digits = 17;

std::string list(const std::vector<double>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + format_scalar(v[i], digits);
    return s + ")";
}

std::string words(const std::vector<std::string>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + v[i];
    return s + ")";
}

}  // namespace

const sixdof::ControllerState& MotionStateFile::controller(const std::string& name) const {
    for (const auto& [n, s] : controllers)
        if (n == name) return s;
    throw_file_error(path, "no saved state for controller '" + name + "'",
                     "restart from a time written by a run with this controller, or start the controller afresh from startTime");
}

std::string motion_state_text(const MotionStateFile& s, const std::string& time_name) {
    std::ostringstream o;
    o << foam_header({"dictionary", "rigidBodyMotionState", time_name + "/uniform", false, ""});
    o << "t               " << format_scalar(s.bodies.t, digits) << ";\n\njoints\n{\n";
    for (const auto& j : s.bodies.joints) {
        o << "    " << j.body << "." << (j.dofs.empty() ? j.type : j.dofs.front()) << "\n    {\n"
          << "        body    " << j.body << ";\n        type    " << j.type << ";\n        dofs    " << words(j.dofs)
          << ";\n        q       " << list(j.q) << ";\n        v       " << list(j.v) << ";\n        a       " << list(j.a)
          << ";\n    }\n";
    }
    o << "}\n\ncontrollers\n{\n";
    for (const auto& [name, c] : s.controllers) {
        o << "    " << name << "\n    {\n";
        for (const auto& [k, v] : c) o << "        " << k << " " << format_scalar(v, digits) << ";\n";
        o << "    }\n";
    }
    o << "}\n";
    if (!s.fluid_wrenches.empty()) {
        o << "\nfluidWrenches\n{\n";
        for (const auto& [body, w] : s.fluid_wrenches) o << "    " << body << " " << list(w) << ";\n";
        o << "}\n";
    }
    o << "\n" << foam_footer();
    return o.str();
}

void write_motion_state(const std::filesystem::path& time_dir, const std::string& time_name, const MotionStateFile& s) {
    std::filesystem::create_directories(time_dir / "uniform");
    write_file_atomic(time_dir / "uniform" / "rigidBodyMotionState", motion_state_text(s, time_name));
}

MotionStateFile read_motion_state(Case& cs, const std::string& time_name) {
    const std::string rel = time_name + "/uniform/rigidBodyMotionState";
    MotionStateFile f;
    f.path = (cs.time_root() / rel).string();
    if (!cs.has_file(rel))
        throw_file_error(f.path, "missing: the run starts from time " + time_name + " but that time holds no rigid-body state",
                         "restart from a time written by a run with bodies, or set startFrom startTime to begin from the initial pose");
    const Dict& d = cs.dict(rel);
    f.bodies.t = d.get<scalar>("t");
    const Dict& joints = d.sub("joints");
    for (const auto& key : joints.keys()) {
        const Dict& j = joints.sub(key);
        sixdof::JointRecord r;
        r.body = j.get<std::string>("body");
        r.type = j.get<std::string>("type");
        r.dofs = j.get<std::vector<std::string>>("dofs");
        r.q = j.get<std::vector<scalar>>("q");
        r.v = j.get<std::vector<scalar>>("v");
        r.a = j.get<std::vector<scalar>>("a");
        if (r.v.size() != r.dofs.size() || r.a.size() != r.dofs.size()) j.fail("v and a need one value per DOF");
        f.bodies.joints.push_back(std::move(r));
    }
    if (const Dict* c = d.sub_or_null("controllers")) {
        for (const auto& name : c->keys()) {
            const Dict& cd = c->sub(name);
            sixdof::ControllerState st;
            for (const auto& k : cd.keys()) st.emplace_back(k, cd.get<scalar>(k));
            f.controllers.emplace_back(name, std::move(st));
        }
    }
    if (const Dict* w = d.sub_or_null("fluidWrenches")) {
        for (const auto& body : w->keys()) {
            std::vector<double> v = w->get<std::vector<scalar>>(body);
            if (v.size() != 6) w->at(body).fail("a fluid wrench has 6 components", "(Fx Fy Fz Mx My Mz)");
            f.fluid_wrenches.emplace_back(body, std::move(v));
        }
    }
    return f;
}

}  // namespace froude::ship
