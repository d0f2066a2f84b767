#include "froude/core/output/wall_function_objects.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/turbulence/wall_distance.hpp"

namespace froude {

namespace {

/// The wall patches an object reports on: all, or those named in `patches` (which must be walls).
std::vector<std::size_t> selected_walls(const Dict& d, const PolyMesh& mesh) {
    std::vector<std::size_t> out;
    if (const Entry* e = d.find("patches")) {
        TokenCursor c(e->tokens(), *e);
        for (const std::string& name : c.read_word_list()) {
            const label p = mesh.find_patch(name);
            if (p < 0) e->fail("no patch '" + name + "' in the mesh", "names of wall patches (constant/polyMesh/boundary)");
            out.push_back(static_cast<std::size_t>(p));
        }
        return out;
    }
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        if (is_wall_patch(mesh.patches()[p])) out.push_back(p);
    }
    return out;
}

/// A field of `name` that is zero in the cells and holds `values` on the selected patches.
template <class T>
std::string field_text(const std::string& name, const PolyMesh& mesh, const std::vector<std::size_t>& patches,
                       const std::vector<std::vector<T>>& values, const DimensionSet& dims, const std::string& time_name, int precision,
                       bool binary) {
    VolField<T> f = calculated_field<T>(name, mesh, std::vector<T>(static_cast<std::size_t>(mesh.n_cells())), dims);
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        if (f.boundary(p).coupled() || f.boundary(p).size() == 0) continue;
        f.boundary(p).restore_values(std::vector<T>(f.boundary(p).size()));
    }
    for (std::size_t i = 0; i < patches.size(); ++i) f.boundary(patches[i]).restore_values(values[i]);
    return write_vol_field(f, time_name, precision, binary);
}

/// What yPlus and wallShearStress share: the schedule, the wall patches, the .dat file rank 0 writes.
class WallReport : public FunctionObject {
protected:
    WallReport(const std::string& name, const Dict& d, const TurbulenceModel& model, const std::filesystem::path& dir, int precision,
               const char* file, const char* header)
        : name_(name), model_(model), every_(d), patches_(selected_walls(d, model.context().fv.mesh())), precision_(precision),
          log_(d.get_or<bool>("log", true)) {
        if (!model.context().fv.comm().master()) return;
        std::filesystem::create_directories(dir);
        out_.open(dir / file);
        out_ << header;
    }
    std::string name_;
    const TurbulenceModel& model_;
    WriteEvery every_;
    std::vector<std::size_t> patches_;
    int precision_;
    bool log_;
    std::ofstream out_;
};

class YPlus final : public WallReport {
public:
    YPlus(const std::string& name, const Dict& d, const TurbulenceModel& model, const std::filesystem::path& dir, int precision)
        : WallReport(name, d, model, dir, precision, "yPlus.dat", "# y+ ()\n# Time\tpatch\tmin\tmax\taverage\n") {}
    void execute(const Time& time, Log& log) override {
        if (!every_.due(time)) return;
        const Communicator& comm = model_.context().fv.comm();
        const PolyMesh& mesh = model_.context().fv.mesh();
        if (log_) log.line("yPlus " + name_ + " write:");
        for (const std::size_t p : patches_) {
            const auto yp = model_.y_plus(p);
            scalar lo = std::numeric_limits<scalar>::max(), hi = std::numeric_limits<scalar>::lowest(), sum = 0;
            for (const scalar v : yp) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
                sum += v;
            }
            lo = comm.min(lo);
            hi = comm.max(hi);
            const scalar n = comm.sum(static_cast<scalar>(yp.size()));
            const scalar avg = n > 0 ? comm.sum(sum) / n : 0;
            const std::string& patch = mesh.patches()[p].name;
            if (log_) {
                log.line("    patch " + patch + " y+ : min = " + format_scalar(lo, precision_) + ", max = " + format_scalar(hi, precision_) +
                         ", average = " + format_scalar(avg, precision_));
            }
            if (out_.is_open()) {
                out_ << time.name() << '\t' << patch << '\t' << format_scalar(lo, precision_) << '\t' << format_scalar(hi, precision_) << '\t'
                     << format_scalar(avg, precision_) << '\n';
            }
        }
        if (out_.is_open()) out_.flush();
    }
    void write_fields(const std::filesystem::path& dir, const std::string& time_name, int precision, bool binary) override {
        std::vector<std::vector<scalar>> v;
        for (const std::size_t p : patches_) v.push_back(model_.y_plus(p));
        write_file_atomic(dir / "yPlus", field_text<scalar>("yPlus", model_.context().fv.mesh(), patches_, v, DimensionSet{}, time_name, precision, binary));
    }

};

class WallShearStress final : public WallReport {
public:
    WallShearStress(const std::string& name, const Dict& d, const TurbulenceModel& model, const std::filesystem::path& dir, int precision)
        : WallReport(name, d, model, dir, precision, "wallShearStress.dat", "# Wall shear stress\n# Time\tpatch\tmin\tmax\n") {}
    std::vector<std::vector<Vec3>> values() const {
        const auto gradU = fvc::grad(model_.context().fv, model_.context().U, "grad(U)");
        std::vector<std::vector<Vec3>> v;
        for (const std::size_t p : patches_) v.push_back(model_.wall_shear_stress(p, gradU));
        return v;
    }
    void execute(const Time& time, Log& log) override {
        if (!every_.due(time)) return;
        const Communicator& comm = model_.context().fv.comm();
        const auto all = values();
        if (log_) log.line("wallShearStress " + name_ + " write:");
        for (std::size_t k = 0; k < patches_.size(); ++k) {
            // Component-wise extremes, as OpenFOAM's min/max of a vector field.
            Vec3 lo, hi;
            for (int c = 0; c < 3; ++c) {
                scalar a = std::numeric_limits<scalar>::max(), b = std::numeric_limits<scalar>::lowest();
                for (const Vec3& t : all[k]) {
                    a = std::min(a, t[c]);
                    b = std::max(b, t[c]);
                }
                lo[c] = comm.min(a);
                hi[c] = comm.max(b);
            }
            auto vec = [&](const Vec3& v) {
                return "(" + format_scalar(v[0], precision_) + " " + format_scalar(v[1], precision_) + " " + format_scalar(v[2], precision_) + ")";
            };
            const std::string& patch = model_.context().fv.mesh().patches()[patches_[k]].name;
            if (log_) log.line("    min/max(" + patch + ") = " + vec(lo) + ", " + vec(hi));
            if (out_.is_open()) out_ << time.name() << '\t' << patch << '\t' << vec(lo) << '\t' << vec(hi) << '\n';
        }
        if (out_.is_open()) out_.flush();
    }
    void write_fields(const std::filesystem::path& dir, const std::string& time_name, int precision, bool binary) override {
        write_file_atomic(dir / "wallShearStress", field_text<Vec3>("wallShearStress", model_.context().fv.mesh(), patches_, values(),
                                                                    DimensionSet{{0, 2, -2, 0, 0, 0, 0}}, time_name, precision, binary));
    }

};

}  // namespace

void add_wall_function_objects(FunctionObjects& objects, const Dict& control_dict, const TurbulenceModel& model,
                               const std::filesystem::path& case_root, const std::string& start_time) {
    const int precision = control_dict.get_or<label>("writePrecision", 6);
    for_each_function(control_dict, {"yPlus", "wallShearStress"}, case_root, start_time,
                      [&](const std::string& type, const std::string& name, const Dict& d, const std::filesystem::path& dir) {
                          if (type == "yPlus") objects.add(std::make_unique<YPlus>(name, d, model, dir, precision));
                          if (type == "wallShearStress") objects.add(std::make_unique<WallShearStress>(name, d, model, dir, precision));
                      });
}

}  // namespace froude
