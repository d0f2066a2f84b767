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

/// The value of whole-mesh face `a` (faceProcAddressing: +-(face + 1)) of a face field as the
/// processor sees it: a flux changes sign on a flipped face.
template <class T>
T face_value(const std::vector<T>& whole_faces, label a) {
    const T& v = whole_faces[static_cast<std::size_t>(std::abs(a) - 1)];
    return a > 0 ? v : -1.0 * v;
}

/// `surface`: a face field (surfaceScalarField: internalField on the internal faces, processor
/// patches hold whole-mesh internal faces); otherwise a cell field.
template <class T>
std::string decompose_as(const Dict& file, const std::string& field_class, const std::string& name, const std::string& time_name,
                         const PolyMesh& whole, const SubMesh& sub, bool surface) {
    const Entry& internal = file.at("internalField");
    const auto cells = read_values<T>(internal);
    if (!cells) internal.fail("internalField must be uniform or nonuniform values");
    const auto n_whole = static_cast<std::size_t>(surface ? whole.n_internal_faces() : whole.n_cells());
    if (!cells->uniform && cells->list.size() != n_whole) {
        internal.fail("internalField has " + std::to_string(cells->list.size()) + " values, the mesh " + std::to_string(n_whole) +
                      (surface ? " internal faces" : " cells"));
    }
    std::string out = header(field_class, name, time_name) + preamble(file);
    if (cells->uniform) {
        out += entry_line("internalField", write_tokens(internal.tokens()), 0);
    } else if (surface) {
        std::vector<T> mine;
        for (label f = 0; f < sub.mesh.n_internal_faces(); ++f) mine.push_back(face_value(cells->list, sub.face_addressing[static_cast<std::size_t>(f)]));
        out += entry_line("internalField", nonuniform(mine), 0);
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
            } else if (surface) {
                std::vector<T> faces;
                for (label f = patch.start; f < patch.start + patch.size; ++f) faces.push_back(face_value(cells->list, sub.face_addressing[static_cast<std::size_t>(f)]));
                out += entry_line("value", nonuniform(faces), 8);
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
            if (!pe && wp.type == "empty") {  // as the solvers read it: an empty patch takes `empty`
                out += entry_line("type", "empty", 8) + "    }\n";
                continue;
            }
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

/// A face field's whole-mesh internal faces: each processor's internal faces and the faces of its
/// processor patches (both sides hold them; they agree), flux signs undone on flipped faces.
template <class T>
std::vector<T> reconstruct_internal_faces(const std::vector<const Dict*>& files, const std::vector<Values<T>>& internal, const PolyMesh& whole,
                                          const std::vector<SubMesh>& subs) {
    std::vector<T> faces(static_cast<std::size_t>(whole.n_internal_faces()));
    auto put = [&](label a, const T& v) { faces[static_cast<std::size_t>(std::abs(a) - 1)] = a > 0 ? v : -1.0 * v; };
    for (std::size_t p = 0; p < files.size(); ++p) {
        const SubMesh& sub = subs[p];
        const Values<T>& v = internal[p];
        if (!v.uniform && v.list.size() != static_cast<std::size_t>(sub.mesh.n_internal_faces())) {
            files[p]->at("internalField").fail("internalField has " + std::to_string(v.list.size()) + " values, the processor mesh " +
                                               std::to_string(sub.mesh.n_internal_faces()) + " internal faces");
        }
        for (label f = 0; f < sub.mesh.n_internal_faces(); ++f) put(sub.face_addressing[static_cast<std::size_t>(f)], v.list[v.uniform ? 0 : static_cast<std::size_t>(f)]);
        const Dict& bf = files[p]->sub("boundaryField");
        for (std::size_t i = 0; i < sub.mesh.patches().size(); ++i) {
            if (sub.boundary_addressing[i] >= 0) continue;
            const Patch& pp = sub.mesh.patches()[i];
            const Entry* e = bf.find(pp.name);
            const Entry* value = e && e->is_dict() ? e->dict().find("value") : nullptr;
            if (!value) bf.fail("no value for processor patch '" + pp.name + "'", "decomposePar's processor entries with their values");
            const auto pv = read_values<T>(*value);
            if (!pv || (!pv->uniform && pv->list.size() != static_cast<std::size_t>(pp.size))) value->fail("not the " + std::to_string(pp.size) + " face values of the patch");
            for (label k = 0; k < pp.size; ++k) put(sub.face_addressing[static_cast<std::size_t>(pp.start + k)], pv->list[pv->uniform ? 0 : static_cast<std::size_t>(k)]);
        }
    }
    return faces;
}

template <class T>
std::string reconstruct_as(const std::vector<const Dict*>& files, const std::string& field_class, const std::string& name,
                           const std::string& time_name, const PolyMesh& whole, const std::vector<SubMesh>& subs, bool surface) {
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
    } else if (surface) {
        out += entry_line("internalField", nonuniform(reconstruct_internal_faces(files, parts_cells, whole, subs)), 0);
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
            if (!e && patch.type == "empty") break;  // written below as `empty`, as the solvers read it
            if (!e || !e->is_dict()) bf.fail("no entry for patch '" + patch.name + "'");
            parts.push_back(&e->dict());
        }
        if (parts.size() < files.size()) {
            out += entry_line("type", "empty", 8) + "    }\n";
            continue;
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
            // Empty patches hold no values (`nonuniform List<scalar> 0()`), whatever their size.
            if (e.is_dict() || patch.type == "empty" || (all_same && (!values || parsed[0]->uniform))) {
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

bool decomposable_field_class(const std::string& field_class) {
    return field_class == "volScalarField" || field_class == "volVectorField" || field_class == "surfaceScalarField";
}

std::string decompose_field_file(const Dict& file, const std::string& field_class, const std::string& name, const std::string& time_name,
                                 const PolyMesh& whole, const SubMesh& sub) {
    if (field_class == "volScalarField") return decompose_as<scalar>(file, field_class, name, time_name, whole, sub, false);
    if (field_class == "surfaceScalarField") return decompose_as<scalar>(file, field_class, name, time_name, whole, sub, true);
    FROUDE_REQUIRE(field_class == "volVectorField", "decomposable_field_class(" + field_class + ")");
    return decompose_as<Vec3>(file, field_class, name, time_name, whole, sub, false);
}

std::string reconstruct_field_file(const std::vector<const Dict*>& files, const std::string& field_class, const std::string& name,
                                   const std::string& time_name, const PolyMesh& whole, const std::vector<SubMesh>& subs) {
    if (field_class == "volScalarField") return reconstruct_as<scalar>(files, field_class, name, time_name, whole, subs, false);
    if (field_class == "surfaceScalarField") return reconstruct_as<scalar>(files, field_class, name, time_name, whole, subs, true);
    FROUDE_REQUIRE(field_class == "volVectorField", "decomposable_field_class(" + field_class + ")");
    return reconstruct_as<Vec3>(files, field_class, name, time_name, whole, subs, false);
}

}  // namespace froude
