#include "froude/core/output/force_function_objects.hpp"

#include <cstdio>
#include <fstream>

#include "froude/core/fvc/fvc.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

/// The forces with the stresses of a kinematic solver times `rho_p` (pressure) and `rho_v(patch, i)` (viscous).
template <class ViscousDensity>
PatchForces integrate_forces(const TurbulenceModel& model, const VolField<scalar>& p, std::span<const std::size_t> patches, scalar rho_p,
                             ViscousDensity&& rho_v, scalar p_ref, const Vec3& centre) {
    const FvContext& fv = model.context().fv;
    const PolyMesh& mesh = fv.mesh();
    const auto gradU = fvc::grad(fv, model.context().U, "grad(U)");
    PatchForces F;
    for (const std::size_t k : patches) {
        const Patch& patch = mesh.patches()[k];
        const auto tau = model.wall_shear_stress(k, gradU);
        const auto pb = p.boundary(k).values();
        for (std::size_t i = 0; i < tau.size(); ++i) {
            const auto f = static_cast<std::size_t>(patch.start) + i;
            const Vec3 r = mesh.face_centres()[f] - centre;
            const Vec3 fp = rho_p * (pb[i] - p_ref) * mesh.face_areas()[f];
            const Vec3 fvis = -rho_v(k, i) * mesh.face_mag_areas()[f] * tau[i];
            F.pressure += fp;
            F.viscous += fvis;
            F.moment_pressure += cross(r, fp);
            F.moment_viscous += cross(r, fvis);
        }
    }
    const Communicator& comm = fv.comm();
    for (Vec3* v : {&F.pressure, &F.viscous, &F.moment_pressure, &F.moment_viscous}) {
        for (int c = 0; c < 3; ++c) (*v)[c] = comm.sum((*v)[c]);
    }
    return F;
}

}  // namespace

PatchForces patch_forces(const TurbulenceModel& model, const VolField<scalar>& p, std::span<const std::size_t> patches, scalar rho,
                         scalar p_ref, const Vec3& centre) {
    return integrate_forces(model, p, patches, rho, [rho](std::size_t, std::size_t) { return rho; }, p_ref, centre);
}

PatchForces patch_forces(const TurbulenceModel& model, const VolField<scalar>& p, std::span<const std::size_t> patches,
                         const VolField<scalar>& rho, scalar p_ref, const Vec3& centre) {
    return integrate_forces(model, p, patches, 1.0, [&rho](std::size_t k, std::size_t i) { return rho.boundary(k).values()[i]; }, p_ref, centre);
}

namespace {

std::string e12(scalar v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12e", v);
    return buf;
}
std::string vec_e12(const Vec3& v) { return "(" + e12(v[0]) + " " + e12(v[1]) + " " + e12(v[2]) + ")"; }
/// A column of OpenFOAM's .dat files: left-aligned in 20 characters.
std::string column(const std::string& s) { return s.size() >= 20 ? s : s + std::string(20 - s.size(), ' '); }

std::vector<std::size_t> named_patches(const Dict& d, const PolyMesh& mesh) {
    const Entry& e = d.at("patches");
    TokenCursor c(e.tokens(), e);
    std::vector<std::size_t> out;
    for (const std::string& name : c.read_word_list()) {
        const label p = mesh.find_patch(name);
        if (p < 0) {
            std::vector<std::string> known;
            for (const Patch& q : mesh.patches()) known.push_back(q.name);
            e.fail("no patch '" + name + "' in the mesh", "names of patches (constant/polyMesh/boundary)", known);
        }
        out.push_back(static_cast<std::size_t>(p));
    }
    return out;
}

/// What forces and forceCoeffs share: the patches, density, reference pressure and centre.
class ForceObject : public FunctionObject {
protected:
    ForceObject(const std::string& name, const Dict& d, const TurbulenceModel& model, const VolField<scalar>& p,
                const VolField<scalar>* rho_field, bool needs_rho_inf)
        : name_(name), model_(model), p_(p), rho_field_(rho_field), every_(d), patches_(named_patches(d, model.context().fv.mesh())),
          log_(d.get_or<bool>("log", true)) {
        if (rho_field) {
            // A solver with a density field (p in Pa): `rho rho;` (OpenFOAM's default), rhoInf only for coefficients.
            if (const Entry* rho = d.find("rho"); rho && rho->get<std::string>() != rho_field->name()) {
                rho->fail("this solver's density field is '" + rho_field->name() + "'", "rho " + rho_field->name() + ";");
            }
            rho_ = needs_rho_inf ? d.get<scalar>("rhoInf") : d.get_or<scalar>("rhoInf", 1.0);
        } else {
            const Entry& rho = d.at("rho");
            if (rho.get<std::string>() != "rhoInf") rho.fail("a density field with an incompressible solver", "rho rhoInf; rhoInf <density>;");
            rho_ = d.get<scalar>("rhoInf");
        }
        p_ref_ = d.get_or<scalar>("pRef", 0.0);
        centre_ = d.contains("CofR") ? d.get<Vec3>("CofR") : d.get_or<Vec3>("CentreOfRotation", Vec3{});
        (void)d.find("porosity");
    }
    PatchForces forces() const {
        return rho_field_ ? patch_forces(model_, p_, patches_, *rho_field_, p_ref_, centre_) : patch_forces(model_, p_, patches_, rho_, p_ref_, centre_);
    }
    static std::ofstream open(const std::filesystem::path& dir, const char* file, bool master) {
        std::ofstream out;
        if (!master) return out;
        std::filesystem::create_directories(dir);
        out.open(dir / file);
        return out;
    }
    std::string name_;
    const TurbulenceModel& model_;
    const VolField<scalar>& p_;
    const VolField<scalar>* rho_field_;  ///< null: a kinematic solver, stresses times rhoInf
    WriteEvery every_;
    std::vector<std::size_t> patches_;
    bool log_;
    scalar rho_ = 1, p_ref_ = 0;  ///< rhoInf (the stresses' factor, or with a density field the coefficients' only)
    Vec3 centre_{};
};

class Forces final : public ForceObject {
public:
    Forces(const std::string& name, const Dict& d, const TurbulenceModel& model, const VolField<scalar>& p, const VolField<scalar>* rho,
           const std::filesystem::path& dir)
        : ForceObject(name, d, model, p, rho, false) {
        const bool master = model.context().fv.comm().master();
        force_ = open(dir, "force.dat", master);
        moment_ = open(dir, "moment.dat", master);
        for (std::ofstream* out : {&force_, &moment_}) {
            if (!out->is_open()) continue;
            *out << column(out == &force_ ? "# Force" : "# Moment") << "\n# CofR              : " << vec_e12(centre_) << "\n#\n"
                 << column("# Time") << "\t(total_x total_y total_z)\t(pressure_x pressure_y pressure_z)\t(viscous_x viscous_y viscous_z)\n";
        }
    }
    void execute(const Time& time, Log& log) override {
        if (!every_.due(time)) return;
        const PatchForces F = forces();
        if (log_) {
            log.line("forces " + name_ + " write:\n    Sum of forces\n        Total    : " + vec_text(F.total()) + "\n        Pressure : " +
                     vec_text(F.pressure) + "\n        Viscous  : " + vec_text(F.viscous) + "\n    Sum of moments\n        Total    : " +
                     vec_text(F.moment()) + "\n        Pressure : " + vec_text(F.moment_pressure) + "\n        Viscous  : " +
                     vec_text(F.moment_viscous) + "\n");
        }
        if (force_.is_open()) {
            force_ << column(time.name()) << '\t' << vec_e12(F.total()) << '\t' << vec_e12(F.pressure) << '\t' << vec_e12(F.viscous) << '\n';
            moment_ << column(time.name()) << '\t' << vec_e12(F.moment()) << '\t' << vec_e12(F.moment_pressure) << '\t' << vec_e12(F.moment_viscous)
                    << '\n';
            force_.flush();
            moment_.flush();
        }
    }

private:
    static std::string vec_text(const Vec3& v) { return "(" + format_scalar(v[0], 12) + " " + format_scalar(v[1], 12) + " " + format_scalar(v[2], 12) + ")"; }
    std::ofstream force_, moment_;
};

class ForceCoeffs final : public ForceObject {
public:
    ForceCoeffs(const std::string& name, const Dict& d, const TurbulenceModel& model, const VolField<scalar>& p, const VolField<scalar>* rho,
                const std::filesystem::path& dir)
        : ForceObject(name, d, model, p, rho, true) {
        lift_ = unit(d, "liftDir");
        drag_ = unit(d, "dragDir");
        side_ = cross(lift_, drag_);
        (void)d.find("pitchAxis");  // OpenFOAM v1912 takes the pitch axis as lift x drag
        mag_u_ = positive(d, "magUInf");
        l_ref_ = positive(d, "lRef");
        a_ref_ = positive(d, "Aref");
        out_ = open(dir, "coefficient.dat", model.context().fv.comm().master());
        if (out_.is_open()) {
            out_ << "# Force coefficients\n# dragDir           : " << vec_e12(drag_) << "\n# sideDir           : " << vec_e12(side_)
                 << "\n# liftDir           : " << vec_e12(lift_) << "\n# rollAxis          : " << vec_e12(drag_)
                 << "\n# pitchAxis         : " << vec_e12(side_) << "\n# yawAxis           : " << vec_e12(lift_)
                 << "\n# magUInf           : " << e12(mag_u_) << "\n# lRef              : " << e12(l_ref_) << "\n# Aref              : " << e12(a_ref_)
                 << "\n# CofR              : " << vec_e12(centre_) << "\n#\n" << column("# Time");
            for (const char* h : {"Cd", "Cs", "Cl", "CmRoll", "CmPitch", "CmYaw", "Cd(f)", "Cd(r)", "Cs(f)", "Cs(r)", "Cl(f)", "Cl(r)"}) out_ << '\t' << column(h);
            out_ << '\n';
        }
    }
    void execute(const Time& time, Log& log) override {
        if (!every_.due(time)) return;
        const PatchForces F = forces();
        const scalar q = 0.5 * rho_ * mag_u_ * mag_u_;
        const scalar fa = 1.0 / (q * a_ref_), ma = fa / l_ref_;
        const scalar cd = dot(F.total(), drag_) * fa, cs = dot(F.total(), side_) * fa, cl = dot(F.total(), lift_) * fa;
        const scalar roll = dot(F.moment(), drag_) * ma, pitch = dot(F.moment(), side_) * ma, yaw = dot(F.moment(), lift_) * ma;
        const std::vector<scalar> row{cd, cs, cl, roll, pitch, yaw, cd / 2 + roll, cd / 2 - roll, cs / 2 + yaw, cs / 2 - yaw, cl / 2 + pitch, cl / 2 - pitch};
        if (log_) {
            auto split = [&](const char* label, const Vec3& dir, scalar scale, scalar total, bool moment) {
                const scalar pr = dot(moment ? F.moment_pressure : F.pressure, dir) * scale;
                const scalar vi = dot(moment ? F.moment_viscous : F.viscous, dir) * scale;
                return std::string("        ") + label + " : " + format_scalar(total, 12) + "\t(pressure: " + format_scalar(pr, 12) + "\tviscous: " +
                       format_scalar(vi, 12) + ")\n";
            };
            std::string text = "forceCoeffs " + name_ + " execute:\n    Coefficients\n";
            text += split("Cd      ", drag_, fa, cd, false) + split("Cs      ", side_, fa, cs, false) + split("Cl      ", lift_, fa, cl, false);
            text += split("CmRoll      ", drag_, ma, roll, true) + split("CmPitch      ", side_, ma, pitch, true) + split("CmYaw      ", lift_, ma, yaw, true);
            const char* names[] = {"Cd(f)", "Cd(r)", "Cs(f)", "Cs(r)", "Cl(f)", "Cl(r)"};
            for (int i = 0; i < 6; ++i) text += std::string("        ") + names[i] + "    : " + format_scalar(row[static_cast<std::size_t>(6 + i)], 12) + "\n";
            log.line(text);
        }
        if (out_.is_open()) {
            out_ << column(time.name());
            for (const scalar v : row) out_ << '\t' << e12(v);
            out_ << '\n';
            out_.flush();
        }
    }

private:
    static Vec3 unit(const Dict& d, const char* key) {
        const Vec3 v = d.get<Vec3>(key);
        if (mag(v) <= 0) d.at(key).fail("a zero vector", "a direction (x y z)");
        return v / mag(v);
    }
    static scalar positive(const Dict& d, const char* key) {
        const scalar v = d.get<scalar>(key);
        if (!(v > 0)) d.at(key).fail("must be positive", std::string(key) + " > 0");
        return v;
    }
    Vec3 lift_, drag_, side_;
    scalar mag_u_ = 1, l_ref_ = 1, a_ref_ = 1;
    std::ofstream out_;
};

}  // namespace

void add_force_function_objects(FunctionObjects& objects, const Dict& control_dict, const TurbulenceModel& model,
                                const VolField<scalar>& p, const std::filesystem::path& case_root, const std::string& start_time,
                                const VolField<scalar>* rho) {
    for_each_function(control_dict, {"forces", "forceCoeffs"}, case_root, start_time,
                      [&](const std::string& type, const std::string& name, const Dict& d, const std::filesystem::path& dir) {
                          if (type == "forces") objects.add(std::make_unique<Forces>(name, d, model, p, rho, dir));
                          if (type == "forceCoeffs") objects.add(std::make_unique<ForceCoeffs>(name, d, model, p, rho, dir));
                      });
}

}  // namespace froude
