#include "froude/core/field/field_io.hpp"

#include <algorithm>

#include "froude/core/bc/generic.hpp"
#include "froude/core/field/field_values.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

template <class T>
std::string vol_field_class() {
    if constexpr (std::is_same_v<T, scalar>) return "volScalarField";
    else if constexpr (std::is_same_v<T, Vec3>) return "volVectorField";
    else if constexpr (std::is_same_v<T, SymmTensor>) return "volSymmTensorField";
    else return "volTensorField";
}

const Entry* find_patch_entry(const Dict& bf, const Patch& p) {
    // OpenFOAM's order: the patch's name, then its groups (literal keys only), then patterns; an
    // empty or cyclic patch that only a pattern matches takes its own condition (null here).
    const Entry* by_name = bf.find(p.name);
    if (by_name && !by_name->is_pattern()) return by_name;
    for (const auto& g : p.in_groups)
        if (const Entry* e = bf.find(g); e && !e->is_pattern()) return e;
    if (p.type == "empty" || p.type == "cyclic") return nullptr;
    return by_name;
}

namespace {

std::string dimensions_text(const DimensionSet& d) {
    std::string s = "[";
    for (std::size_t i = 0; i < d.exponents.size(); ++i) s += (i ? " " : "") + format_scalar(d.exponents[i], 6);
    return s + "]";
}

std::string pad_key(const std::string& k) {
    std::string s = k;
    s.resize(std::max<std::size_t>(16, k.size() + 1), ' ');
    return s;
}

}  // namespace

/// A field from its cell values and a boundaryField dictionary.
template <class T>
VolField<T> build_vol_field(const std::string& name, DimensionSet dims, std::vector<T> cells, const Dict& bf,
                            const PolyMesh& mesh, const BcRegistries& bcs, const FieldReadOptions& opts) {
    const BcRegistry<T>& registry = bcs.get<T>();
    typename VolField<T>::Boundary boundary;
    std::vector<InputError> errors;
    std::vector<const Entry*> matched;
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        const Entry* e = find_patch_entry(bf, patch);
        matched.push_back(e);
        try {
            const bool constraint = patch.type == "empty" || patch.type == "cyclic";
            if (!e && constraint) {
                // As OpenFOAM for empty (and setConstraintTypes for cyclic): the patch's own condition.
                const Dict implied = parse_dictionary("type " + patch.type + ";", "<" + name + " boundaryField " + patch.name + ">");
                boundary.push_back(registry.create(patch.type, implied.at("type"), mesh, static_cast<label>(p), implied, cells));
                continue;
            }
            if (!e) {
                InputErrorInfo info;
                info.pos = bf.pos();
                info.message = "no boundary condition for patch '" + patch.name + "' (type " + patch.type + ") in field " + name;
                info.key_path = bf.path();
                info.expected = "an entry '" + patch.name + "' (or a pattern or group matching it) in boundaryField";
                throw InputError(std::move(info));
            }
            const Dict& pd = e->dict();
            const std::string type = pd.get<std::string>("type");
            if (constraint && type != patch.type) {
                pd.at("type").fail("patch '" + patch.name + "' is of type " + patch.type + ", so its condition must be '" + patch.type +
                                       "', not '" + type + "'",
                                   "type " + patch.type + ";");
            }
            if (opts.keep_unknown_bcs && !registry.contains(type)) {
                boundary.push_back(std::make_unique<Generic<T>>(mesh, static_cast<label>(p), pd, cells));
            } else {
                boundary.push_back(registry.create_checked(type, pd.at("type"), pd, mesh, static_cast<label>(p), pd, cells));
            }
        } catch (const InputError& err) {
            errors.push_back(err);
        }
    }
    if (errors.size() == 1) throw errors.front();
    if (!errors.empty()) throw InputErrors(std::move(errors));
    // Entries for patches this mesh does not have (a tutorial's leftover `defaultFaces`) are
    // ignored, as OpenFOAM does: they cannot set anything, and a misspelt patch is reported above
    // as the patch without a condition.
    for (const std::string& key : bf.keys()) {
        const Entry* e = bf.find(key);
        if (e && e->is_dict() && std::find(matched.begin(), matched.end(), e) == matched.end()) e->dict().mark_all_read();
    }
    return VolField<T>(name, mesh, dims, std::move(cells), std::move(boundary));
}

template <class T>
VolField<T> vol_field_from_dict(const std::string& name, const Dict& file, const PolyMesh& mesh, const BcRegistries& bcs,
                                const FieldReadOptions& opts) {
    const DimensionSet dims = file.get<DimensionSet>("dimensions");
    std::vector<T> cells = read_field_values<T>(file.at("internalField"), static_cast<std::size_t>(mesh.n_cells()));
    return build_vol_field<T>(name, dims, std::move(cells), file.sub("boundaryField"), mesh, bcs, opts);
}

template <class T>
VolField<T> restore_vol_field(const FieldData& data, const PolyMesh& mesh, const BcRegistries& bcs, const FieldReadOptions& opts) {
    constexpr int nc = n_components_v<T>;
    FROUDE_REQUIRE(data.n_components == nc && data.values.size() == static_cast<std::size_t>(mesh.n_cells()) * nc,
                   data.name + ": stored values do not fit a " + vol_field_class<T>() + " on this mesh");
    const Dict text = parse_dictionary("dimensions " + data.dimensions + ";\nboundaryField\n{\n" + data.boundary_text + "}\n",
                                       "<" + data.name + " boundary conditions>");
    VolField<T> f = build_vol_field<T>(data.name, text.get<DimensionSet>("dimensions"), unflatten<T>(data.values),
                                       text.sub("boundaryField"), mesh, bcs, opts);
    for (const PatchData& p : data.patches) {
        const label i = mesh.find_patch(p.name);
        FROUDE_REQUIRE(i >= 0, "stored patch " + p.name + " is not in the mesh");
        f.boundary(static_cast<std::size_t>(i)).restore_values(unflatten<T>(p.values));
    }
    return f;
}

template <class T>
VolField<T> vol_field_from_file(const std::string& name, const Dict& d, const PolyMesh& mesh, const BcRegistries& bcs,
                                const FieldReadOptions& opts) {
    const Dict* header = d.sub_or_null("FoamFile");
    const std::string cls = header ? header->get_or<std::string>("class", "") : "";
    if (cls != vol_field_class<T>()) {
        InputErrorInfo info;
        info.pos = header ? header->pos() : d.pos();
        info.message = "field file is a '" + cls + "', not a " + vol_field_class<T>();
        info.expected = "FoamFile { class " + vol_field_class<T>() + "; }";
        throw InputError(std::move(info));
    }
    header->mark_all_read();
    return vol_field_from_dict<T>(name, d, mesh, bcs, opts);
}

template <class T>
VolField<T> read_vol_field(const std::filesystem::path& file, const PolyMesh& mesh, const BcRegistries& bcs,
                           const ParseOptions& parse, const FieldReadOptions& opts) {
    return vol_field_from_file<T>(file.filename().string(), read_dictionary(file, parse), mesh, bcs, opts);
}

template <class T>
std::string write_vol_field(const VolField<T>& f, const std::string& time_name, int precision, bool binary) {
    std::string s = foam_header({vol_field_class<T>(), f.name(), time_name, binary, ""});
    s += pad_key("dimensions") + dimensions_text(f.dimensions()) + ";\n\n";
    s += pad_key("internalField") + write_field_values<T>(f.cells(), precision, binary) + ";\n\n";
    s += "boundaryField\n{\n";
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        s += "    " + f.boundary(p).patch().name + "\n    {\n" + f.boundary(p).write(precision, binary) + "    }\n";
    }
    s += "}\n";
    return s + foam_footer();
}

template <class T>
FieldData to_field_data(const VolField<T>& f, int precision) {
    FieldData d;
    d.name = f.name();
    d.class_name = vol_field_class<T>();
    d.n_components = n_components_v<T>;
    d.dimensions = dimensions_text(f.dimensions());
    d.values = flatten<T>(f.cells());
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        d.patches.push_back({f.boundary(p).patch().name, flatten<T>(f.boundary(p).values())});
        d.boundary_text += "    " + f.boundary(p).patch().name + "\n    {\n" + f.boundary(p).write(precision, false) + "    }\n";
    }
    return d;
}

std::string write_surface_field(const SurfaceField<scalar>& f, const std::string& time_name, int precision, bool binary) {
    const PolyMesh& mesh = f.mesh();
    std::string s = foam_header({"surfaceScalarField", f.name(), time_name, binary, ""});
    s += pad_key("dimensions") + dimensions_text(f.dimensions()) + ";\n\n";
    const auto internal = f.faces().first(static_cast<std::size_t>(mesh.n_internal_faces()));
    s += pad_key("internalField") + write_field_values<scalar>(internal, precision, binary) + ";\n\n";
    s += "boundaryField\n{\n";
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        const bool empty = patch.type == "empty";
        const std::string type = empty || patch.type == "processor" || patch.type == "cyclic" ? patch.type : "calculated";  // as OpenFOAM writes phi
        s += "    " + patch.name + "\n    {\n        " + pad_key("type") + type + ";\n";
        const auto v = empty ? std::span<const scalar>() : f.patch(p);
        s += "        " + pad_key("value") + (empty ? std::string("nonuniform List<scalar> 0()") : write_field_values<scalar>(v, precision, binary)) + ";\n    }\n";
    }
    s += "}\n";
    return s + foam_footer();
}

SurfaceField<scalar> read_surface_field(const std::string& name, const Dict& file, const PolyMesh& mesh) {
    const Entry& dims = file.at("dimensions");
    TokenCursor dc(dims.tokens(), dims);
    const DimensionSet d = dc.read_dimensions();
    std::vector<scalar> faces(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    const auto internal = read_field_values<scalar>(file.at("internalField"), static_cast<std::size_t>(mesh.n_internal_faces()));
    std::copy(internal.begin(), internal.end(), faces.begin());
    const Dict& bf = file.sub("boundaryField");
    for (const Patch& patch : mesh.patches()) {
        const Entry* e = find_patch_entry(bf, patch);
        if (patch.type == "empty") {
            if (e) e->dict().mark_all_read();
            continue;
        }
        if (!e) bf.fail("no entry for patch '" + patch.name + "'", "one entry per patch of constant/polyMesh/boundary");
        const auto v = read_field_values<scalar>(e->dict().at("value"), static_cast<std::size_t>(patch.size));
        e->dict().find("type");
        std::copy(v.begin(), v.end(), faces.begin() + patch.start);
    }
    return SurfaceField<scalar>(name, mesh, d, std::move(faces));
}

std::string field_file_class(const std::filesystem::path& file) {
    const std::string text = read_file(file);
    Lexer lex(text, file.string());
    const Dict h = read_foam_header(lex);
    return h.get_or<std::string>("class", "");
}

std::string write_field_data(const FieldData& d, const std::string& time_name, int precision, bool binary) {
    std::string s = foam_header({d.class_name, d.name, time_name, binary, ""});
    s += pad_key("dimensions") + d.dimensions + ";\n\n";
    std::string internal;
    switch (d.n_components) {
        case 1: internal = write_field_values<scalar>(std::span<const scalar>(d.values), precision, binary); break;
        case 3: internal = write_field_values<Vec3>(std::span<const Vec3>(reinterpret_cast<const Vec3*>(d.values.data()), d.values.size() / 3), precision, binary); break;
        case 6: internal = write_field_values<SymmTensor>(std::span<const SymmTensor>(reinterpret_cast<const SymmTensor*>(d.values.data()), d.values.size() / 6), precision, binary); break;
        default: internal = write_field_values<Tensor>(std::span<const Tensor>(reinterpret_cast<const Tensor*>(d.values.data()), d.values.size() / 9), precision, binary); break;
    }
    s += pad_key("internalField") + internal + ";\n\nboundaryField\n{\n" + d.boundary_text + "}\n";
    return s + foam_footer();
}

#define FROUDE_INSTANTIATE(T)                                                                                     \
    template std::string vol_field_class<T>();                                                                    \
    template VolField<T> vol_field_from_dict<T>(const std::string&, const Dict&, const PolyMesh&, const BcRegistries&, \
                                                const FieldReadOptions&);                                         \
    template VolField<T> vol_field_from_file<T>(const std::string&, const Dict&, const PolyMesh&, const BcRegistries&, \
                                                const FieldReadOptions&);                                         \
    template VolField<T> read_vol_field<T>(const std::filesystem::path&, const PolyMesh&, const BcRegistries&,     \
                                           const ParseOptions&, const FieldReadOptions&);                         \
    template std::string write_vol_field<T>(const VolField<T>&, const std::string&, int, bool);                   \
    template FieldData to_field_data<T>(const VolField<T>&, int);                                                  \
    template VolField<T> restore_vol_field<T>(const FieldData&, const PolyMesh&, const BcRegistries&, const FieldReadOptions&);
FROUDE_INSTANTIATE(scalar)
FROUDE_INSTANTIATE(Vec3)
FROUDE_INSTANTIATE(SymmTensor)
FROUDE_INSTANTIATE(Tensor)
#undef FROUDE_INSTANTIATE

}  // namespace froude
