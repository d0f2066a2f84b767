#include "froude/core/mesh/poly_mesh_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "froude/core/io/file_io.hpp"
#include "froude/core/mesh/cyclic_pairing.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

namespace fs = std::filesystem;

struct OpenFile {
    std::string text;
    std::unique_ptr<Lexer> lex;
    Dict header;
    std::string path;
};

OpenFile open_foam_file(const fs::path& p) {
    OpenFile f;
    const auto found = find_file_or_gz(p);
    f.path = found ? found->string() : p.string();
    f.text = read_file(p);
    f.lex = std::make_unique<Lexer>(f.text, f.path);
    f.header = read_foam_header(*f.lex);
    return f;
}


std::vector<label> read_label_file(const fs::path& p) {
    OpenFile f = open_foam_file(p);
    std::vector<label> v;
    f.lex->read_labels(v);
    return v;
}

std::vector<Vec3> read_points(const fs::path& p) {
    OpenFile f = open_foam_file(p);
    const auto block = f.lex->read_numeric_list(3, false).block;
    std::vector<Vec3> pts(block->n_items());
    std::memcpy(static_cast<void*>(pts.data()), block->values.data(), block->values.size() * sizeof(double));
    return pts;
}

void read_faces(const fs::path& p, std::vector<label>& offsets, std::vector<label>& labels) {
    OpenFile f = open_foam_file(p);
    const std::string cls = f.header.get_or<std::string>("class", "faceList");
    if (cls == "faceCompactList") {
        f.lex->read_labels(offsets);
        f.lex->read_labels(labels);
        if (offsets.empty() || offsets.back() != static_cast<label>(labels.size())) {
            f.lex->fail("faceCompactList offsets do not match the number of point labels");
        }
    } else {
        f.lex->read_label_list_list(offsets, labels);
    }
}

/// `N ( name { ... } ... )` as in polyMesh/boundary and the zone files.
std::vector<std::pair<std::string, Dict>> read_dict_list(const fs::path& p) {
    OpenFile f = open_foam_file(p);
    std::vector<std::pair<std::string, Dict>> out;
    auto count = f.lex->next();
    if (!count || !count->is_number()) f.lex->fail("expected the number of entries", "N ( name { ... } ... )");
    auto open = f.lex->next();
    if (!open || !open->is_punct('(')) f.lex->fail("expected '(' opening the list", "N ( ... )");
    while (true) {
        auto t = f.lex->next();
        if (!t) f.lex->fail("list not closed", "')'");
        if (t->is_punct(')')) break;
        if (!t->is_word() && t->kind != TokenKind::String) f.lex->fail("expected a name", "name { ... }");
        auto brace = f.lex->next();
        if (!brace || !brace->is_punct('{')) f.lex->fail("expected '{' after " + t->text, "name { ... }");
        Dict d(t->text, SourcePos{f.path, t->line, t->column});
        parse_dictionary_body(*f.lex, d);
        out.emplace_back(t->text, std::move(d));
    }
    if (static_cast<std::size_t>(count->number) != out.size()) {
        f.lex->fail("list has " + std::to_string(out.size()) + " entries but its size says " + count->text);
    }
    return out;
}

std::vector<Patch> read_boundary(const fs::path& p) {
    std::vector<Patch> patches;
    for (auto& [name, d] : read_dict_list(p)) {
        Patch patch;
        patch.name = name;
        patch.type = d.get<std::string>("type");
        patch.size = d.get<label>("nFaces");
        patch.start = d.get<label>("startFace");
        if (d.contains("inGroups")) patch.in_groups = d.get<std::vector<std::string>>("inGroups");
        for (std::size_t i = 0; i < d.size(); ++i) {
            const Entry& e = d.entry(i);
            if (e.key() == "type" || e.key() == "nFaces" || e.key() == "startFace" || e.key() == "inGroups") continue;
            if (e.is_dict()) {
                patch.extra.emplace_back(e.key(), "{\n" + write_dict_entries(*e.raw_dict(), 2) + "    }");
            } else {
                patch.extra.emplace_back(e.key(), write_tokens(e.tokens()));
            }
        }
        patches.push_back(std::move(patch));
    }
    return patches;
}

std::vector<Zone> read_zones(const fs::path& p, const char* labels_key) {
    std::vector<Zone> zones;
    if (!find_file_or_gz(p)) return zones;
    for (auto& [name, d] : read_dict_list(p)) {
        Zone z;
        z.name = name;
        z.items = d.get<std::vector<label>>(labels_key);
        if (d.contains("flipMap")) {
            for (label v : d.get<std::vector<label>>("flipMap")) z.flip_map.push_back(static_cast<char>(v != 0));
        }
        zones.push_back(std::move(z));
    }
    return zones;
}

// ---- writing ----

template <class T>
void append_raw(std::string& s, const T* data, std::size_t n) {
    s.append(reinterpret_cast<const char*>(data), n * sizeof(T));
}

std::string label_list_body(std::span<const label> v, bool binary) {
    std::string s = std::to_string(v.size()) + "\n(";
    if (binary) {
        append_raw(s, v.data(), v.size());
        return s + ")\n";
    }
    s += "\n";
    for (label x : v) s += std::to_string(x) + "\n";
    return s + ")\n";
}

std::string write_header(const char* cls, const char* object, bool binary, const std::string& note = {}) {
    return foam_header({cls, object, "constant/polyMesh", binary, note});
}

}  // namespace

PolyMesh read_poly_mesh(const fs::path& dir) {
    std::vector<label> offsets, labels;
    read_faces(dir / "faces", offsets, labels);
    std::vector<label> owner = read_label_file(dir / "owner");
    std::vector<label> neighbour = read_label_file(dir / "neighbour");
    auto size_error = [&](const char* file, const std::string& what) {
        InputErrorInfo info;
        info.pos.file = (dir / file).string();
        info.message = what;
        info.hint = "the polyMesh files do not belong together (regenerate the mesh)";
        throw InputError(std::move(info));
    };
    if (owner.size() + 1 != offsets.size()) {
        size_error("owner", "owner has " + std::to_string(owner.size()) + " entries but faces has " +
                                std::to_string(offsets.size() - 1) + " faces");
    }
    if (neighbour.size() > owner.size()) {
        size_error("neighbour", "neighbour has " + std::to_string(neighbour.size()) + " entries, more than the " +
                                    std::to_string(owner.size()) + " faces");
    }
    PolyMesh mesh(read_points(dir / "points"), std::move(offsets), std::move(labels), std::move(owner),
                  std::move(neighbour), read_boundary(dir / "boundary"));
    mesh.cell_zones() = read_zones(dir / "cellZones", "cellLabels");
    mesh.face_zones() = read_zones(dir / "faceZones", "faceLabels");
    mesh.point_zones() = read_zones(dir / "pointZones", "pointLabels");
    // Cyclic halves that do not match are an error of this mesh's boundary file, found here.
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        if (mesh.patches()[p].type != "cyclic") continue;
        try {
            (void)cyclic_pairing(mesh, static_cast<label>(p));
        } catch (const InputError& e) {
            InputErrorInfo info = e.info();
            info.pos.file = (dir / "boundary").string();
            throw InputError(std::move(info));
        }
    }
    return mesh;
}

void write_points_file(const PolyMesh& mesh, const fs::path& file, const MeshWriteOptions& opts) {
    const bool bin = opts.binary;
    std::string s = write_header("vectorField", "points", bin);
    const auto pts = mesh.points();
    s += std::to_string(pts.size()) + "\n(";
    if (bin) {
        append_raw(s, reinterpret_cast<const double*>(pts.data()), pts.size() * 3);
        s += ")\n";
    } else {
        s += "\n";
        for (const Vec3& p : pts) {
            s += "(" + format_scalar(p.x(), opts.precision) + " " + format_scalar(p.y(), opts.precision) + " " +
                 format_scalar(p.z(), opts.precision) + ")\n";
        }
        s += ")\n";
    }
    write_file_atomic(file, s + foam_footer(), opts.compress);
}

void write_poly_mesh(const PolyMesh& mesh, const fs::path& dir, const MeshWriteOptions& opts) {
    const bool bin = opts.binary;
    const std::string note = "nPoints:" + std::to_string(mesh.n_points()) + "  nCells:" + std::to_string(mesh.n_cells()) +
                             "  nFaces:" + std::to_string(mesh.n_faces()) +
                             "  nInternalFaces:" + std::to_string(mesh.n_internal_faces());
    write_points_file(mesh, dir / "points", opts);
    {
        std::string s = write_header(bin ? "faceCompactList" : "faceList", "faces", bin);
        if (bin) {
            s += label_list_body(mesh.face_offsets(), true) + "\n" + label_list_body(mesh.face_point_labels(), true);
        } else {
            s += std::to_string(mesh.n_faces()) + "\n(\n";
            for (label f = 0; f < mesh.n_faces(); ++f) {
                const auto pts = mesh.face(f);
                s += std::to_string(pts.size()) + "(";
                for (std::size_t i = 0; i < pts.size(); ++i) s += (i ? " " : "") + std::to_string(pts[i]);
                s += ")\n";
            }
            s += ")\n";
        }
        write_file_atomic(dir / "faces", s + foam_footer(), opts.compress);
    }
    write_file_atomic(dir / "owner", write_header("labelList", "owner", bin, note) + label_list_body(mesh.owner(), bin) + foam_footer(),
                      opts.compress);
    write_file_atomic(dir / "neighbour",
                      write_header("labelList", "neighbour", bin, note) + label_list_body(mesh.neighbour(), bin) + foam_footer(),
                      opts.compress);
    {
        std::string s = write_header("polyBoundaryMesh", "boundary", false);
        s += std::to_string(mesh.patches().size()) + "\n(\n";
        for (const Patch& p : mesh.patches()) {
            s += "    " + p.name + "\n    {\n";
            auto kv = [&](const std::string& k, const std::string& v) {
                std::string key = k;
                key.resize(std::max<std::size_t>(16, k.size() + 1), ' ');
                s += "        " + key + v + ";\n";
            };
            kv("type", p.type);
            if (!p.in_groups.empty()) {
                std::string g = std::to_string(p.in_groups.size()) + "(";
                for (std::size_t i = 0; i < p.in_groups.size(); ++i) g += (i ? " " : "") + p.in_groups[i];
                kv("inGroups", g + ")");
            }
            kv("nFaces", std::to_string(p.size));
            kv("startFace", std::to_string(p.start));
            for (const auto& [k, v] : p.extra) {
                if (!v.empty() && v[0] == '{') {
                    s += "        " + k + "\n        " + v + "\n";
                } else {
                    kv(k, v);
                }
            }
            s += "    }\n";
        }
        s += ")\n";
        write_file_atomic(dir / "boundary", s + foam_footer(), false);
    }
    write_zone_files(mesh, dir, opts);
}

void write_zone_files(const PolyMesh& mesh, const fs::path& dir, const MeshWriteOptions& opts) {
    auto write_zones = [&](const std::vector<Zone>& zones, const char* file, const char* type, const char* key) {
        if (zones.empty()) {
            // No zones left (topoSet removed them): no stale file either.
            std::error_code ec;
            fs::remove(dir / file, ec);
            fs::remove(dir / (std::string(file) + ".gz"), ec);
            return;
        }
        std::string s = foam_header({"regIOobject", file, "constant/polyMesh", false, ""});
        s += std::to_string(zones.size()) + "\n(\n";
        // As OpenFOAM writes them: an empty list as 0(), a face zone always with its flipMap.
        auto list = [](const std::string& k, const char* list_type, std::span<const label> items) {
            return k + " " + (items.empty() ? std::string("0()\n") : std::string(list_type) + " " + label_list_body(items, false));
        };
        const bool face_zone = std::string(type) == "faceZone";
        for (const Zone& z : zones) {
            s += z.name + "\n{\n    type " + type + ";\n" + list(key, "List<label>", z.items);
            if (face_zone || !z.flip_map.empty()) {
                std::vector<label> flips(z.flip_map.begin(), z.flip_map.end());
                s += ";\n" + list("flipMap", "List<bool>", flips);
            }
            s += ";\n}\n";
        }
        s += ")\n";
        write_file_atomic(dir / file, s + foam_footer(), opts.compress);
    };
    write_zones(mesh.cell_zones(), "cellZones", "cellZone", "cellLabels");
    write_zones(mesh.face_zones(), "faceZones", "faceZone", "faceLabels");
    write_zones(mesh.point_zones(), "pointZones", "pointZone", "pointLabels");
}

std::vector<label> read_label_list_file(const std::filesystem::path& file) { return read_label_file(file); }

void write_label_list_file(const std::filesystem::path& file, std::span<const label> values) {
    const std::string object = file.filename().string();
    write_file_atomic(file, write_header("labelList", object.c_str(), false) + label_list_body(values, false) + foam_footer());
}

std::vector<label> read_set_file(const std::filesystem::path& file) {
    std::vector<label> v = read_label_file(file);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

void write_set_file(const std::filesystem::path& file, const std::string& class_name, std::span<const label> items) {
    const std::string object = file.filename().string();
    write_file_atomic(file, foam_header({class_name, object, "constant/polyMesh/sets", false, ""}) + label_list_body(items, false) +
                                foam_footer());
}

}  // namespace froude
