#include "froude/core/field/field_decomposition.hpp"

#include <charconv>
#include <optional>

#include "froude/core/field/field_io.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// The shortest text that reads back as the same double (exact round trip, no noise digits).
std::string value_text(scalar v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return {buf, r.ptr};
}
std::string value_text(const Vec3& v) { return "(" + value_text(v.x()) + " " + value_text(v.y()) + " " + value_text(v.z()) + ")"; }
template <class T> const char* list_type();
template <> const char* list_type<scalar>() { return "List<scalar>"; }
template <> const char* list_type<Vec3>() { return "List<vector>"; }

template <class T>
std::string nonuniform(const std::vector<T>& v) {
    std::string s = std::string("nonuniform ") + list_type<T>() + " " + std::to_string(v.size()) + "\n(\n";
    for (const T& x : v) s += value_text(x) + "\n";
    return s + ")";
}

/// A value entry: uniform (one value) or nonuniform (a list); nullopt for anything else.
template <class T>
struct Values {
    bool uniform = false;
    std::vector<T> list;  ///< one value when uniform
};

template <class T>
std::optional<Values<T>> read_values(const Entry& e) {
    if (e.is_dict() || e.tokens().empty() || !e.tokens()[0].is_word()) return std::nullopt;
    const std::string& kind = e.tokens()[0].text;
    if (kind != "uniform" && kind != "nonuniform") return std::nullopt;
    TokenCursor c(e.tokens(), e);
    c.next();
    Values<T> v;
    v.uniform = kind == "uniform";
    if (v.uniform) {
        v.list.push_back(c.read_value<T>());
    } else {
        if (!c.at_end() && c.peek().is_word()) c.next();  // List<scalar>
        v.list = c.read_list<T>();
    }
    c.expect_end();
    return v;
}

std::string entry_line(const std::string& key, const std::string& value, int indent) {
    std::string k = key;
    k.resize(std::max<std::size_t>(16, key.size() + 1), ' ');
    return std::string(static_cast<std::size_t>(indent), ' ') + k + value + ";\n";
}

/// An entry written back as read.
std::string verbatim(const Entry& e, int indent) {
    if (e.is_dict()) {
        const std::string pad(static_cast<std::size_t>(indent), ' ');
        return pad + e.key() + "\n" + pad + "{\n" + write_dict_entries(e.dict(), indent + 4) + pad + "}\n";
    }
    return entry_line(e.key(), write_tokens(e.tokens()), indent);
}

/// Top-level entries other than the field data (dimensions, referenceLevel, ...).
std::string preamble(const Dict& file) {
    std::string s;
    for (std::size_t i = 0; i < file.size(); ++i) {
        const Entry& e = file.entry(i);
        if (e.key() == "FoamFile" || e.key() == "internalField" || e.key() == "boundaryField") continue;
        s += verbatim(e, 0);
    }
    return s;
}

std::string header(const std::string& field_class, const std::string& name, const std::string& time_name) {
    return foam_header({field_class, name, time_name, false, {}});
}

template <class T>
std::string decompose_as(const Dict& file, const std::string& field_class, const std::string& name, const std::string& time_name,
                         const PolyMesh& whole, const SubMesh& sub) {
    const Entry& internal = file.at("internalField");
    const auto cells = read_values<T>(internal);
    if (!cells) internal.fail("internalField must be uniform or nonuniform values");
    if (!cells->uniform && cells->list.size() != static_cast<std::size_t>(whole.n_cells())) {
        internal.fail("internalField has " + std::to_string(cells->list.size()) + " values, the mesh " + std::to_string(whole.n_cells()) + " cells");
    }
    std::string out = header(field_class, name, time_name) + preamble(file);
    if (cells->uniform) {
        out += entry_line("internalField", write_tokens(internal.tokens()), 0);
    } else {
        std::vector<T> mine;
        for (label c : sub.cell_addressing) mine.push_back(cells->list[static_cast<std::size_t>(c)]);
        out += entry_line("internalField", nonuniform(mine), 0);
    }
    const Dict& bf = file.sub("boundaryField");
    out += "boundaryField\n{\n";
    for (std::size_t i = 0; i < sub.mesh.patches().size(); ++i) {
        const Patch& patch = sub.mesh.patches()[i];
        const label whole_patch = sub.boundary_addressing[i];
        out += "    " + patch.name + "\n    {\n";
        if (whole_patch < 0) {
            out += entry_line("type", "processor", 8);
            if (cells->uniform) {
                out += entry_line("value", write_tokens(internal.tokens()), 8);
            } else {
                std::vector<T> faces;
                for (label f = patch.start; f < patch.start + patch.size; ++f) {
                    const auto w = static_cast<std::size_t>(std::abs(sub.face_addressing[static_cast<std::size_t>(f)]) - 1);
                    const scalar wt = whole.weights()[w];
                    faces.push_back(wt * cells->list[static_cast<std::size_t>(whole.owner()[w])] +
                                    (1 - wt) * cells->list[static_cast<std::size_t>(whole.neighbour()[w])]);
                }
                out += entry_line("value", nonuniform(faces), 8);
            }
        } else {
            const Patch& wp = whole.patches()[static_cast<std::size_t>(whole_patch)];
            const Entry* pe = find_patch_entry(bf, wp);
            if (!pe || !pe->is_dict()) bf.fail("no entry for patch '" + wp.name + "'", "an entry '" + wp.name + "' in boundaryField");
            const Dict& pd = pe->dict();
            for (std::size_t k = 0; k < pd.size(); ++k) {
                const Entry& e = pd.entry(k);
                const auto v = read_values<T>(e);
                if (v && !v->uniform && v->list.size() == static_cast<std::size_t>(wp.size)) {
                    std::vector<T> part;
                    for (label f = patch.start; f < patch.start + patch.size; ++f) {
                        const label w = std::abs(sub.face_addressing[static_cast<std::size_t>(f)]) - 1;
                        part.push_back(v->list[static_cast<std::size_t>(w - wp.start)]);
                    }
                    out += entry_line(e.key(), nonuniform(part), 8);
                } else {
                    out += verbatim(e, 8);
                }
            }
        }
        out += "    }\n";
    }
    return out + "}\n" + foam_footer();
}

template <class T>
std::string reconstruct_as(const std::vector<const Dict*>& files, const std::string& field_class, const std::string& name,
                           const std::string& time_name, const PolyMesh& whole, const std::vector<SubMesh>& subs) {
    FROUDE_REQUIRE(files.size() == subs.size() && !files.empty(), "one field file per processor");
    // Cells: uniform stays uniform when every processor has the same text.
    std::string out = header(field_class, name, time_name) + preamble(*files[0]);
    const std::string first_internal = write_tokens(files[0]->at("internalField").tokens());
    bool same = true;
    std::vector<Values<T>> parts_cells;  // each processor's internalField, parsed once
    for (const Dict* f : files) {
        const Entry& e = f->at("internalField");
        auto v = read_values<T>(e);
        if (!v) e.fail("internalField must be uniform or nonuniform values");
        same = same && v->uniform && write_tokens(e.tokens()) == first_internal;
        parts_cells.push_back(std::move(*v));
    }
    if (same) {
        out += entry_line("internalField", first_internal, 0);
    } else {
        std::vector<T> cells(static_cast<std::size_t>(whole.n_cells()));
        for (std::size_t p = 0; p < files.size(); ++p) {
            const Values<T>& v = parts_cells[p];
            const auto& ca = subs[p].cell_addressing;
            if (!v.uniform && v.list.size() != ca.size()) {
                files[p]->at("internalField").fail("internalField has " + std::to_string(v.list.size()) + " values, the processor mesh " + std::to_string(ca.size()) + " cells");
            }
            for (std::size_t c = 0; c < ca.size(); ++c) cells[static_cast<std::size_t>(ca[c])] = v.list[v.uniform ? 0 : c];
        }
        out += entry_line("internalField", nonuniform(cells), 0);
    }
    out += "boundaryField\n{\n";
    for (std::size_t wp = 0; wp < whole.patches().size(); ++wp) {
        const Patch& patch = whole.patches()[wp];
        out += "    " + patch.name + "\n    {\n";
        // The entry of this patch on every processor (each sub-mesh lists every whole patch).
        std::vector<const Dict*> parts;
        for (std::size_t p = 0; p < files.size(); ++p) {
            const Dict& bf = files[p]->sub("boundaryField");
            const Entry* e = bf.find(patch.name);
            if (!e || !e->is_dict()) bf.fail("no entry for patch '" + patch.name + "'");
            parts.push_back(&e->dict());
        }
        const Dict& first = *parts[0];
        for (std::size_t k = 0; k < first.size(); ++k) {
            const Entry& e = first.entry(k);
            const std::string text = write_tokens(e.tokens());
            // The entry on every processor, its values parsed once (parts[0] is `first`).
            bool all_same = !e.is_dict();
            bool values = true;
            std::vector<const Entry*> entries;
            std::vector<std::optional<Values<T>>> parsed;
            for (const Dict* d : parts) {
                const Entry* o = d->find(e.key());
                all_same = all_same && o && !o->is_dict() && write_tokens(o->tokens()) == text;
                parsed.push_back(o ? read_values<T>(*o) : std::nullopt);
                values = values && parsed.back().has_value();
                entries.push_back(o);
            }
            if (e.is_dict() || (all_same && (!values || parsed[0]->uniform))) {
                out += verbatim(e, 8);
                continue;
            }
            if (!values) e.fail("differs between processors and is not a list of values", "the same entry on every processor");
            std::vector<T> faces(static_cast<std::size_t>(patch.size));
            for (std::size_t p = 0; p < parts.size(); ++p) {
                const Patch& sp = subs[p].mesh.patches()[wp];
                const Values<T>& v = *parsed[p];
                if (!v.uniform && v.list.size() != static_cast<std::size_t>(sp.size)) {
                    entries[p]->fail("has " + std::to_string(v.list.size()) + " values, the processor patch " + std::to_string(sp.size) + " faces");
                }
                for (label i = 0; i < sp.size; ++i) {
                    const label w = std::abs(subs[p].face_addressing[static_cast<std::size_t>(sp.start + i)]) - 1;
                    faces[static_cast<std::size_t>(w - patch.start)] = v.list[v.uniform ? 0 : static_cast<std::size_t>(i)];
                }
            }
            out += entry_line(e.key(), nonuniform(faces), 8);
        }
        out += "    }\n";
    }
    return out + "}\n" + foam_footer();
}

}  // namespace

bool decomposable_field_class(const std::string& field_class) { return field_class == "volScalarField" || field_class == "volVectorField"; }

std::string decompose_field_file(const Dict& file, const std::string& field_class, const std::string& name, const std::string& time_name,
                                 const PolyMesh& whole, const SubMesh& sub) {
    if (field_class == "volScalarField") return decompose_as<scalar>(file, field_class, name, time_name, whole, sub);
    FROUDE_REQUIRE(field_class == "volVectorField", "decomposable_field_class(" + field_class + ")");
    return decompose_as<Vec3>(file, field_class, name, time_name, whole, sub);
}

std::string reconstruct_field_file(const std::vector<const Dict*>& files, const std::string& field_class, const std::string& name,
                                   const std::string& time_name, const PolyMesh& whole, const std::vector<SubMesh>& subs) {
    if (field_class == "volScalarField") return reconstruct_as<scalar>(files, field_class, name, time_name, whole, subs);
    FROUDE_REQUIRE(field_class == "volVectorField", "decomposable_field_class(" + field_class + ")");
    return reconstruct_as<Vec3>(files, field_class, name, time_name, whole, subs);
}

}  // namespace froude
