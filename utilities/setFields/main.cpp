// froude setFields: sets cell values of fields from system/setFieldsDict, as OpenFOAM's setFields:
// defaultFieldValues everywhere, then each region's fieldValues in the cells it selects (regions
// in order, later ones win). Fields are read from and written back to the start time's directory;
// every patch value takes its cell's value, as OpenFOAM's setFields does.
// Froude's addition: `volumeFractions yes;` in a boxToCell region (one box) gives the cells the box
// cuts the fraction of their volume inside it, f v + (1 - f) v_old, for scalar values (a free
// surface at rest then starts exactly level); vector values go to the cells whose centres are inside.
#include <iostream>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/mesh/cell_sources.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"

namespace {

using namespace froude;

/// One `volScalarFieldValue alpha.water 1` of a fieldValues list.
struct FieldValue {
    bool vector = false;
    std::string field;
    scalar s = 0;
    Vec3 v{};
};

std::vector<FieldValue> read_field_values(const Entry& e) {
    TokenCursor cur(e.tokens(), e);
    cur.expect_punct('(');
    std::vector<FieldValue> out;
    while (!cur.accept_punct(')')) {
        const std::string kind = cur.read_word();
        FieldValue fv;
        if (kind == "volVectorFieldValue") fv.vector = true;
        else if (kind != "volScalarFieldValue") e.fail("unknown field value type '" + kind + "'", "volScalarFieldValue or volVectorFieldValue");
        fv.field = cur.read_word();
        if (fv.vector) fv.v = cur.read_value<Vec3>();
        else fv.s = cur.read_scalar();
        out.push_back(fv);
    }
    cur.expect_end();
    return out;
}

/// The fields setFields changes, read once and written at the end (nothing is written if any
/// input is wrong).
class FieldStore {
public:
    FieldStore(Case& cs, const PolyMesh& mesh, std::string time_name) : case_(cs), mesh_(mesh), time_(std::move(time_name)) {
        register_bcs(bcs_);
    }
    template <class T>
    VolField<T>& get(const std::string& name, const Entry& where) {
        auto& fields = store<T>();
        auto it = fields.find(name);
        if (it != fields.end()) return it->second;
        const std::string rel = time_ + "/" + name;
        if (!case_.has_file(rel)) where.fail("field file " + (case_.time_root() / rel).string() + " does not exist", "an existing field of the case");
        FieldReadOptions opts;
        opts.keep_unknown_bcs = true;
        return fields.emplace(name, vol_field_from_file<T>(name, case_.dict(rel), mesh_, bcs_, opts)).first->second;
    }
    void set(const FieldValue& v, const std::vector<label>* cells, const Entry& where, const std::vector<scalar>* fractions = nullptr) {
        if (v.vector) assign(get<Vec3>(v.field, where), v.v, cells);
        else if (fractions) blend(get<scalar>(v.field, where), v.s, *fractions);
        else assign(get<scalar>(v.field, where), v.s, cells);
        std::cout << "    Setting internal values of " << (v.vector ? "volVectorField " : "volScalarField ") << v.field << "\n";
    }
    void write(int precision, bool binary) {
        auto write_all = [&](auto& fields) {
            for (auto& [name, f] : fields) {
                // Patch values follow their cells (OpenFOAM's setFields).
                for (std::size_t p = 0; p < f.n_patches(); ++p) {
                    const Patch& patch = mesh_.patches()[p];
                    if (patch.type == "empty" || f.boundary(p).size() == 0) continue;
                    std::vector<std::remove_cvref_t<decltype(f.cells()[0])>> v(f.boundary(p).size());
                    for (std::size_t i = 0; i < v.size(); ++i) v[i] = f.cells()[static_cast<std::size_t>(mesh_.owner()[static_cast<std::size_t>(patch.start) + i])];
                    f.boundary(p).restore_values(v);
                }
                write_file_atomic(case_.time_root() / time_ / name, write_vol_field(f, time_, precision, binary));
            }
        };
        write_all(scalars_);
        write_all(vectors_);
    }

private:
    template <class T>
    std::map<std::string, VolField<T>>& store() {
        if constexpr (std::is_same_v<T, scalar>) return scalars_;
        else return vectors_;
    }
    static void blend(VolField<scalar>& f, scalar value, const std::vector<scalar>& fractions) {
        auto c = f.cells();
        for (std::size_t i = 0; i < c.size(); ++i) c[i] = fractions[i] * value + (1 - fractions[i]) * c[i];
    }
    template <class T>
    static void assign(VolField<T>& f, const T& value, const std::vector<label>* cells) {
        auto c = f.cells();
        if (!cells) std::fill(c.begin(), c.end(), value);
        else for (const label i : *cells) c[static_cast<std::size_t>(i)] = value;
    }
    Case& case_;
    const PolyMesh& mesh_;
    std::string time_;
    BcRegistries bcs_;
    std::map<std::string, VolField<scalar>> scalars_;
    std::map<std::string, VolField<Vec3>> vectors_;
};

}  // namespace

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto run = froude::RunContext::from_command_line(argc, argv, "setFields",
                                                         "Set cell values of fields in regions (system/setFieldsDict), as OpenFOAM's setFields.");
        if (run.help_requested()) return 0;
        froude::Case& cs = run.case_dir();
        const auto control = froude::RunControl::from_dict(cs.dict("system/controlDict"));
        const auto [t0, t0_name] = cs.start_time(control);
        cs.dict("system/controlDict").mark_all_read();  // the solver's keys, not setFields' to check
        const froude::PolyMesh mesh = froude::read_poly_mesh(cs.time_root() / "constant" / "polyMesh");
        std::cout << "Reading setFieldsDict\n\n";
        const froude::Dict& dict = cs.dict("system/setFieldsDict");
        FieldStore fields(cs, mesh, t0_name);

        if (const froude::Entry* e = dict.find("defaultFieldValues")) {
            std::cout << "Setting field default values\n";
            for (const auto& v : read_field_values(*e)) fields.set(v, nullptr, *e);
            std::cout << "\n";
        }
        froude::CellSourceRegistry sources("cell source");
        froude::register_cell_sources(sources);
        std::cout << "Setting field region values\n";
        for (const froude::NamedDict& region : froude::read_named_dicts(dict.at("regions"), "boxToCell { box (0 0 0) (1 1 1); fieldValues (...); }")) {
            const auto source = sources.create_checked(region.name, dict.at("regions"), region.dict, region.dict);
            const std::vector<froude::label> cells = source->select(mesh);
            std::vector<froude::scalar> fractions;
            if (region.dict.get_or<bool>("volumeFractions", false)) {
                if (source->half_spaces().empty()) {
                    region.dict.at("volumeFractions").fail("volume fractions need a region that is one convex shape", "a boxToCell with one box");
                }
                fractions = source->volume_fractions(mesh);
                std::size_t cut = 0;
                for (const auto f : fractions) cut += (f > 0 && f < 1) ? 1 : 0;
                std::cout << "    " << region.name << ": " << cells.size() << " cells (centres inside), " << cut << " cut cells with volume fractions\n";
            } else {
                std::cout << "    " << region.name << ": " << cells.size() << " cells\n";
            }
            for (const auto& v : read_field_values(region.dict.at("fieldValues"))) {
                fields.set(v, &cells, region.dict.at("fieldValues"), fractions.empty() ? nullptr : &fractions);
            }
            std::vector<const froude::Entry*> unread;
            region.dict.collect_unread(unread);
            for (const froude::Entry* u : unread) u->fail("unknown key '" + u->key() + "' in " + region.name, "the keys of " + region.name + " (froude help)");
        }
        run.check_inputs();
        fields.write(control.write_precision, control.write_binary);
        return run.finish();
    });
}
