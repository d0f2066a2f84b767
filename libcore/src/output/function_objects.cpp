#include "froude/core/output/function_objects.hpp"

#include <algorithm>

#include <cmath>
#include <limits>

#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

label find_cell(const PolyMesh& mesh, const Vec3& x) {
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    for (label c = 0; c < mesh.n_cells(); ++c) {
        bool inside = true;
        for (label k = offsets[static_cast<std::size_t>(c)]; k < offsets[static_cast<std::size_t>(c) + 1] && inside; ++k) {
            const auto f = static_cast<std::size_t>(faces[static_cast<std::size_t>(k)]);
            const Vec3 S = mesh.owner()[f] == c ? mesh.face_areas()[f] : -mesh.face_areas()[f];  // outward
            inside = dot(x - mesh.face_centres()[f], S) <= 1e-12 * mesh.face_mag_areas()[f];
        }
        if (inside) return c;
    }
    return -1;
}

namespace {

std::string value_text(scalar v, int precision) { return format_scalar(v, precision); }
std::string value_text(const Vec3& v, int precision) {
    return "(" + format_scalar(v[0], precision) + " " + format_scalar(v[1], precision) + " " + format_scalar(v[2], precision) + ")";
}
/// What fieldMinMax compares: a scalar's value, a vector's magnitude (OpenFOAM's `mode magnitude`).
scalar magnitude(scalar v) { return v; }
scalar magnitude(const Vec3& v) { return mag(v); }

/// writeControl timeStep / writeInterval N (OpenFOAM's defaults: every step).
/// The fields named in `fields (p U)`, in that order, each found in the solver's set (InputError
/// otherwise); `visit(fn)` calls fn with each field (scalar or vector).
struct Selected {
    struct Item {
        const VolField<scalar>* s = nullptr;
        const VolField<Vec3>* v = nullptr;
    };
    std::vector<Item> items;
    Selected(const Dict& d, const FieldSet& set) {
        const Entry& e = d.at("fields");
        TokenCursor c(e.tokens(), e);
        for (const std::string& name : c.read_word_list()) {
            Item item;
            for (const auto* f : set.scalars)
                if (f->name() == name) item.s = f;
            for (const auto* f : set.vectors)
                if (f->name() == name) item.v = f;
            if (!item.s && !item.v) {
                std::vector<std::string> names;
                for (const auto* f : set.scalars) names.push_back(f->name());
                for (const auto* f : set.vectors) names.push_back(f->name());
                e.fail("no field '" + name + "' in this solver", "one of its fields", names);
            }
            items.push_back(item);
        }
    }
    template <class Fn>
    void visit(Fn&& fn) const {
        for (const Item& i : items) {
            if (i.s) fn(*i.s);
            else fn(*i.v);
        }
    }
};

/// The component values of a scalar or vector, for the reductions.
void put(std::vector<scalar>& buf, std::size_t at, scalar v) { buf[at] = v; }
void put(std::vector<scalar>& buf, std::size_t at, const Vec3& v) {
    for (int k = 0; k < 3; ++k) buf[at + static_cast<std::size_t>(k)] = v[k];
}
scalar take(const std::vector<scalar>& buf, std::size_t at, scalar) { return buf[at]; }
Vec3 take(const std::vector<scalar>& buf, std::size_t at, const Vec3&) { return Vec3{buf[at], buf[at + 1], buf[at + 2]}; }

/// In a parallel run each probe belongs to the lowest rank whose cells contain it; the values are
/// summed to every rank (zeros from the others) and rank 0 writes, as OpenFOAM's master does.
class Probes final : public FunctionObject {
public:
    Probes(const std::string& name, const Dict& d, const PolyMesh& mesh, const std::filesystem::path& dir, const FieldSet& set, int precision,
           const Communicator& comm)
        : every_(d), fields_(d, set), precision_(precision), comm_(comm) {
        const Entry& e = d.at("probeLocations");
        TokenCursor c(e.tokens(), e);
        points_ = c.read_list<Vec3>();
        for (const Vec3& x : points_) {
            const label cell = find_cell(mesh, x);
            const scalar owner = comm.min(cell >= 0 ? static_cast<scalar>(comm.rank()) : static_cast<scalar>(comm.size()));
            if (owner >= comm.size()) e.fail("probe location " + value_text(x, 6) + " is outside the mesh", "points inside the mesh");
            cells_.push_back(static_cast<int>(owner) == comm.rank() ? cell : -1);
        }
        if (!comm.master()) return;
        std::filesystem::create_directories(dir);
        auto open = [&](const std::string& field) {
            auto out = std::make_unique<std::ofstream>(dir / field);
            for (std::size_t i = 0; i < points_.size(); ++i) *out << "# Probe " << i << " " << value_text(points_[i], 6) << "\n";
            *out << "#" << std::string(8, ' ') << "Probe";
            for (std::size_t i = 0; i < points_.size(); ++i) *out << "\t" << i;
            *out << "\n#" << std::string(9, ' ') << "Time\n";
            files_.push_back(std::move(out));
        };
        fields_.visit([&](const auto& f) { open(f.name()); });
        (void)name;
    }
    void execute(const Time& time, Log&) override {
        if (!every_.due(time)) return;
        std::size_t k = 0;
        auto row = [&](const auto& field) {
            using T = std::decay_t<decltype(field.cells()[0])>;
            constexpr auto nc = static_cast<std::size_t>(n_components_v<T>);
            std::vector<scalar> buf(cells_.size() * nc, 0.0);
            for (std::size_t i = 0; i < cells_.size(); ++i) {
                if (cells_[i] >= 0) put(buf, i * nc, field.cells()[static_cast<std::size_t>(cells_[i])]);
            }
            comm_.sum(buf);
            if (!comm_.master()) return;
            std::ofstream& out = *files_[k++];
            out << time.name();
            for (std::size_t i = 0; i < cells_.size(); ++i) out << "\t" << value_text(take(buf, i * nc, T{}), precision_);
            out << "\n" << std::flush;
        };
        fields_.visit(row);
    }

private:
    WriteEvery every_;
    Selected fields_;
    int precision_;
    const Communicator& comm_;
    std::vector<Vec3> points_;
    std::vector<label> cells_;
    std::vector<std::unique_ptr<std::ofstream>> files_;
};

class FieldMinMax final : public FunctionObject {
public:
    FieldMinMax(const std::string& name, const Dict& d, const PolyMesh& mesh, const std::filesystem::path& dir, const FieldSet& set,
                int precision, const Communicator& comm)
        : name_(name), mesh_(mesh), every_(d), fields_(d, set), precision_(precision), log_(d.get_or<bool>("log", true)), comm_(comm) {
        d.get_choice_or("mode", {"magnitude"}, "magnitude");
        d.get_or<bool>("location", true);
        if (!comm.master()) return;
        std::filesystem::create_directories(dir);
        out_.open(dir / "fieldMinMax.dat");
        out_ << "# Field minima and maxima\n# Time\tfield\tmin\tlocation(min)\tmax\tlocation(max)\n";
    }
    void execute(const Time& time, Log& log) override {
        if (!every_.due(time)) return;
        if (log_) log.line("fieldMinMax " + name_ + " write:");
        // Over cells and the faces of every non-empty patch (as OpenFOAM's fieldMinMax); a face
        // is reported with its owner cell and its own centre.
        auto one = [&](const auto& field) {
            const auto cells = field.cells();
            struct Extreme {
                scalar value;
                std::size_t cell;
                Vec3 at;
            };
            Extreme lo{magnitude(cells[0]), 0, mesh_.cell_centres()[0]}, hi = lo;
            auto consider = [&](scalar v, std::size_t cell, const Vec3& at) {
                if (v < lo.value) lo = {v, cell, at};
                if (v > hi.value) hi = {v, cell, at};
            };
            for (std::size_t c = 1; c < cells.size(); ++c) consider(magnitude(cells[c]), c, mesh_.cell_centres()[c]);
            for (std::size_t p = 0; p < field.n_patches(); ++p) {
                const Patch& patch = mesh_.patches()[p];
                if (patch.type == "empty" || field.boundary(p).coupled()) continue;
                const auto v = field.boundary(p).values();
                for (std::size_t i = 0; i < v.size(); ++i) {
                    const auto f = static_cast<std::size_t>(patch.start) + i;
                    consider(magnitude(v[i]), static_cast<std::size_t>(mesh_.owner()[f]), mesh_.face_centres()[f]);
                }
            }
            // Over all processes: the extreme, then its (lowest) rank's cell and location.
            auto global = [&](Extreme& e, bool is_min, int& rank) {
                const scalar v = is_min ? comm_.min(e.value) : comm_.max(e.value);
                // (size() only if no rank holds v: a NaN; rank 0's then)
                const scalar r = comm_.min(e.value == v ? static_cast<scalar>(comm_.rank()) : static_cast<scalar>(comm_.size()));
                rank = r < comm_.size() ? static_cast<int>(r) : 0;
                std::vector<scalar> buf(4, 0.0);
                if (rank == comm_.rank()) buf = {static_cast<scalar>(e.cell), e.at[0], e.at[1], e.at[2]};
                comm_.sum(buf);
                e = {v, static_cast<std::size_t>(std::llround(buf[0])), Vec3{buf[1], buf[2], buf[3]}};
            };
            int rank_lo = 0, rank_hi = 0;
            global(lo, true, rank_lo);
            global(hi, false, rank_hi);
            if (!comm_.master()) return;
            const bool vector = !std::is_same_v<std::decay_t<decltype(cells[0])>, scalar>;
            const std::string label = vector ? "mag(" + field.name() + ")" : field.name();
            const std::string vmin = format_scalar(lo.value, precision_), vmax = format_scalar(hi.value, precision_);
            const std::string xmin = value_text(lo.at, precision_), xmax = value_text(hi.at, precision_);
            out_ << time.name() << "\t" << label << "\t" << vmin << "\t" << xmin << "\t" << vmax << "\t" << xmax << "\n";
            if (log_) {
                // In parallel, as OpenFOAM: the processor and its own cell number.
                auto on = [&](int r) { return comm_.parallel() ? " on processor " + std::to_string(r) : std::string(); };
                log.line("    min(" + label + ") = " + vmin + " in cell " + std::to_string(lo.cell) + " at location " + xmin + on(rank_lo));
                log.line("    max(" + label + ") = " + vmax + " in cell " + std::to_string(hi.cell) + " at location " + xmax + on(rank_hi));
            }
        };
        fields_.visit(one);
        out_ << std::flush;
    }

private:
    std::string name_;
    const PolyMesh& mesh_;
    WriteEvery every_;
    Selected fields_;
    int precision_;
    bool log_;
    const Communicator& comm_;
    std::ofstream out_;
};

}  // namespace

void for_each_function(const Dict& control_dict, const std::vector<std::string>& types, const std::filesystem::path& case_root,
                       const std::string& start_time,
                       const std::function<void(const std::string&, const std::string&, const Dict&, const std::filesystem::path&)>& make) {
    const Dict* functions = control_dict.sub_or_null("functions");
    if (!functions) return;
    for (std::size_t i = 0; i < functions->size(); ++i) {
        const Entry& e = functions->entry(i);
        if (!e.raw_dict()) continue;
        const Dict& d = *e.raw_dict();
        const Entry* t = d.find("type");
        if (!t) continue;
        const std::string type = t->get<std::string>();
        if (std::find(types.begin(), types.end(), type) == types.end()) continue;
        make(type, e.key(), d, case_root / "postProcessing" / e.key() / start_time);
        e.mark_read();
        if (const Entry* libs = d.find("libs")) libs->mark_read();
    }
}

FunctionObjects::FunctionObjects(const Dict& control_dict, const PolyMesh& mesh, const std::filesystem::path& case_root,
                                 const std::string& start_time, const FieldSet& fields, const Communicator& comm) {
    const int precision = control_dict.get_or<label>("writePrecision", 6);
    for_each_function(control_dict, {"probes", "fieldMinMax"}, case_root, start_time,
                      [&](const std::string& type, const std::string& name, const Dict& d, const std::filesystem::path& dir) {
                          if (type == "probes") objects_.push_back(std::make_unique<Probes>(name, d, mesh, dir, fields, precision, comm));
                          if (type == "fieldMinMax") objects_.push_back(std::make_unique<FieldMinMax>(name, d, mesh, dir, fields, precision, comm));
                      });
}

void FunctionObjects::execute(const Time& time, Log& log) {
    for (auto& f : objects_) f->execute(time, log);
}

void FunctionObjects::write_fields(const std::filesystem::path& dir, const std::string& time_name, int precision, bool binary) {
    for (auto& f : objects_) f->write_fields(dir, time_name, precision, binary);
}

WriteEvery::WriteEvery(const Dict& d) {
    const std::string control = d.get_choice_or("writeControl", {"timeStep", "writeTime", "outputTime"}, "timeStep");
    at_write_times = control != "timeStep";
    interval = d.get_or<label>("writeInterval", 1);
    if (interval < 1) d.at("writeInterval").fail("writeInterval must be at least 1", "an integer >= 1");
}

}  // namespace froude
