#include "froude/core/mesh/topo_set.hpp"

#include <algorithm>
#include <iterator>
#include <ostream>
#include <regex>

#include "froude/core/io/parser.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/mesh/cell_sources.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace fs = std::filesystem;

namespace {

using Labels = std::vector<label>;

Labels set_union(const Labels& a, const Labels& b) {
    Labels r;
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r));
    return r;
}
Labels set_difference(const Labels& a, const Labels& b) {
    Labels r;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r));
    return r;
}
Labels set_intersection(const Labels& a, const Labels& b) {
    Labels r;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r));
    return r;
}
Labels complement(const Labels& a, label n) {
    Labels r;
    r.reserve(static_cast<std::size_t>(n) - a.size());
    std::size_t k = 0;
    for (label i = 0; i < n; ++i) {
        if (k < a.size() && a[k] == i) ++k;
        else r.push_back(i);
    }
    return r;
}
Labels from_flags(const std::vector<char>& flags) {
    Labels r;
    for (std::size_t i = 0; i < flags.size(); ++i) {
        if (flags[i]) r.push_back(static_cast<label>(i));
    }
    return r;
}

/// The names in `set` (one word) or `sets` (a list).
std::vector<std::string> set_names(const Dict& info) {
    if (const Entry* e = info.find("sets")) return e->get<std::vector<std::string>>();
    return {info.at("set").get<std::string>()};
}

/// Cells with at most `n` neighbouring cells (internal faces and coupled boundary faces).
Labels cells_with_few_neighbours(const PolyMesh& mesh, label n) {
    std::vector<label> count(static_cast<std::size_t>(mesh.n_cells()), 0);
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    for (label f = 0; f < mesh.n_internal_faces(); ++f) {
        ++count[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])];
        ++count[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])];
    }
    for (const Patch& p : mesh.patches()) {
        if (!p.is_coupled()) continue;
        for (label f = p.start; f < p.start + p.size; ++f) ++count[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])];
    }
    Labels r;
    for (std::size_t c = 0; c < count.size(); ++c) {
        if (count[c] <= n) r.push_back(static_cast<label>(c));
    }
    return r;
}

/// Face centres inside any of the boxes of `box` / `boxes`.
Labels faces_in_boxes(const PolyMesh& mesh, const Dict& info) {
    const Entry* one = info.find("box");
    const Entry& src = one ? *one : info.at("boxes");
    TokenCursor cur(src.tokens(), src);
    std::vector<std::pair<Vec3, Vec3>> boxes;
    const bool many = !one;
    if (many) cur.expect_punct('(');
    do {
        const Vec3 lo = cur.read_value<Vec3>(), hi = cur.read_value<Vec3>();
        boxes.emplace_back(lo, hi);
    } while (many && !cur.accept_punct(')'));
    cur.expect_end();
    Labels r;
    const auto Cf = mesh.face_centres();
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const Vec3& x = Cf[static_cast<std::size_t>(f)];
        for (const auto& [lo, hi] : boxes) {
            if (x[0] >= lo[0] && x[0] <= hi[0] && x[1] >= lo[1] && x[1] <= hi[1] && x[2] >= lo[2] && x[2] <= hi[2]) {
                r.push_back(f);
                break;
            }
        }
    }
    return r;
}

}  // namespace

TopoSets::TopoSets(PolyMesh& mesh, fs::path polymesh_dir) : mesh_(mesh), dir_(std::move(polymesh_dir)) {}

std::vector<label>& TopoSets::get(Sets& sets, const std::string& name, const char* type, const Entry& where) {
    auto it = sets.find(name);
    if (it != sets.end() && !it->second.removed) return it->second.items;
    const fs::path file = dir_ / "sets" / name;
    if (it == sets.end() && (fs::exists(file) || fs::exists(file.string() + ".gz"))) {
        Set s;
        s.items = read_set_file(file);
        const label n = std::string(type) == "cellSet" ? mesh_.n_cells() : mesh_.n_faces();
        if (!s.items.empty() && (s.items.front() < 0 || s.items.back() >= n)) {
            where.fail(std::string(type) + " " + name + " (" + file.string() + ") holds labels outside the mesh's 0.." + std::to_string(n - 1),
                       "a set made for this mesh (run topoSet again after changing the mesh)");
        }
        return sets.emplace(name, std::move(s)).first->second.items;
    }
    where.fail("there is no " + std::string(type) + " '" + name + "' (" + file.string() + ")", "a set made by an earlier action or topoSet run");
}

std::vector<label> TopoSets::select_cells(const std::string& source, const Entry& where, const Dict& info) {
    if (source == "cellToCell") {
        Labels r;
        for (const auto& n : set_names(info)) r = set_union(r, cell_set(n, info.find("sets") ? info.at("sets") : info.at("set")));
        return r;
    }
    if (source == "setToCellZone") return cell_set(info.get<std::string>("set"), info.at("set"));
    if (source == "nbrToCell") {
        const Entry& e = info.at("neighbours");
        const label n = e.get<label>();
        if (n < 0) e.fail("must not be negative", "neighbours N; (cells with at most N neighbouring cells)");
        return cells_with_few_neighbours(mesh_, n);
    }
    if (source == "faceToCell") {
        const Labels& faces = face_set(info.get<std::string>("set"), info.at("set"));
        const std::string option = info.get_choice("option", {"owner", "neighbour", "any", "all"});
        const auto own = mesh_.owner();
        const auto nei = mesh_.neighbour();
        std::vector<char> in(static_cast<std::size_t>(mesh_.n_cells()), 0);
        if (option == "all") {
            // Cells all of whose faces are in the set.
            std::vector<char> face_in(static_cast<std::size_t>(mesh_.n_faces()), 0);
            for (const label f : faces) face_in[static_cast<std::size_t>(f)] = 1;
            const auto offs = mesh_.cell_face_offsets();
            const auto cf = mesh_.cell_face_labels();
            for (label c = 0; c < mesh_.n_cells(); ++c) {
                bool all = true;
                for (label k = offs[static_cast<std::size_t>(c)]; k < offs[static_cast<std::size_t>(c) + 1] && all; ++k) {
                    all = face_in[static_cast<std::size_t>(cf[static_cast<std::size_t>(k)])] != 0;
                }
                in[static_cast<std::size_t>(c)] = all ? 1 : 0;
            }
        } else {
            for (const label f : faces) {
                const bool internal = f < mesh_.n_internal_faces();
                if (option != "neighbour") in[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] = 1;
                if (option != "owner" && internal) in[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])] = 1;
            }
        }
        return from_flags(in);
    }
    CellSourceRegistry registry("cell source");
    register_cell_sources(registry);
    if (!registry.contains(source)) {
        InputErrorInfo err;
        err.pos = where.value_pos();
        err.message = "unknown cell source '" + source + "'";
        err.key_path = where.key_path();
        err.choices = registry.names();
        for (const char* n : {"cellToCell", "faceToCell", "nbrToCell", "setToCellZone"}) err.choices.emplace_back(n);
        std::sort(err.choices.begin(), err.choices.end());
        const std::string guess = did_you_mean(source, err.choices);
        if (!guess.empty()) err.hint = "did you mean '" + guess + "'?";
        throw InputError(std::move(err));
    }
    return registry.create_checked(source, where, info, info)->select(mesh_);
}

std::vector<label> TopoSets::select_faces(const std::string& source, const Entry& where, const Dict& info) {
    if (source == "boxToFace") return faces_in_boxes(mesh_, info);
    if (source == "faceToFace") {
        Labels r;
        for (const auto& n : set_names(info)) r = set_union(r, face_set(n, info.find("sets") ? info.at("sets") : info.at("set")));
        return r;
    }
    if (source == "patchToFace") {
        const Entry& e = info.find("patch") ? info.at("patch") : info.at("name");
        const std::string pattern = e.get<std::string>();
        std::regex re;
        try {
            re = std::regex(pattern);
        } catch (const std::regex_error&) {
            e.fail("not a valid regular expression", "a patch name or a regular expression");
        }
        Labels r;
        bool any = false;
        for (const Patch& p : mesh_.patches()) {
            if (!std::regex_match(p.name, re)) continue;
            any = true;
            for (label f = p.start; f < p.start + p.size; ++f) r.push_back(f);
        }
        if (!any) {
            std::string names;
            for (const Patch& p : mesh_.patches()) names += (names.empty() ? "" : " ") + p.name;
            e.fail("no patch matches '" + pattern + "'", "one of the mesh's patches: " + names);
        }
        return r;
    }
    if (source == "cellToFace") {
        const Labels& cells = cell_set(info.get<std::string>("set"), info.at("set"));
        const std::string option = info.get_choice("option", {"all", "both"});
        std::vector<char> cell_in(static_cast<std::size_t>(mesh_.n_cells()), 0);
        for (const label c : cells) cell_in[static_cast<std::size_t>(c)] = 1;
        const auto own = mesh_.owner();
        const auto nei = mesh_.neighbour();
        Labels r;
        for (label f = 0; f < mesh_.n_faces(); ++f) {
            const bool o = cell_in[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] != 0;
            const bool n = f < mesh_.n_internal_faces() && cell_in[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])] != 0;
            if (option == "all" ? (o || n) : (o && n)) r.push_back(f);
        }
        return r;
    }
    if (source == "zoneToFace") {
        const Entry& e = info.find("zone") ? info.at("zone") : info.at("name");
        const std::string name = e.get<std::string>();
        for (const Zone& z : mesh_.face_zones()) {
            if (z.name != name) continue;
            Labels r = z.items;
            std::sort(r.begin(), r.end());
            return r;
        }
        e.fail("there is no faceZone '" + name + "'", "a faceZone of constant/polyMesh/faceZones");
    }
    InputErrorInfo err;
    err.pos = where.value_pos();
    err.message = "unknown face source '" + source + "'";
    err.key_path = where.key_path();
    err.choices = {"boxToFace", "cellToFace", "faceToFace", "patchToFace", "zoneToFace"};
    const std::string guess = did_you_mean(source, err.choices);
    if (!guess.empty()) err.hint = "did you mean '" + guess + "'?";
    throw InputError(std::move(err));
}

void TopoSets::run_action(const Dict& a, std::ostream& log) {
    const std::string name = a.get<std::string>("name");
    const std::string type = a.get_choice("type", {"cellSet", "faceSet", "cellZoneSet"});
    const std::string action = a.get_choice("action", {"new", "add", "subtract", "delete", "subset", "invert", "clear", "remove"});
    const bool is_face = type == "faceSet";
    const bool is_zone = type == "cellZoneSet";
    const label n_items = is_face ? mesh_.n_faces() : mesh_.n_cells();

    // The set (or zone) the action changes: a cellZoneSet is the cellZone of that name.
    Labels current;
    bool exists = false;
    Zone* zone = nullptr;
    if (is_zone) {
        for (Zone& z : mesh_.cell_zones()) {
            if (z.name == name) zone = &z;
        }
        exists = zone != nullptr;
        if (zone) {
            current = zone->items;
            std::sort(current.begin(), current.end());
        }
    } else {
        Sets& sets = is_face ? faces_ : cells_;
        const fs::path file = dir_ / "sets" / name;
        const auto it = sets.find(name);
        exists = it != sets.end() ? !it->second.removed : fs::exists(file) || fs::exists(file.string() + ".gz");
        if (exists && action != "new" && action != "remove") current = get(sets, name, type.c_str(), a.at("name"));
    }
    if (!exists && action != "new" && action != "remove") {
        a.at("action").fail("action '" + action + "' needs an existing " + type + " '" + name + "'", "action new; first");
    }

    Labels result = current;
    if (action == "new" || action == "add" || action == "subtract" || action == "delete" || action == "subset") {
        const Entry& src = a.at("source");
        const std::string source = src.get<std::string>();
        const Dict* sub = a.sub_or_null("sourceInfo");
        const Dict& info = sub ? *sub : a;
        log << (action == "new" ? "Created " : "Read ") << type << " " << name;
        if (action != "new") log << " (size " << current.size() << ")";
        log << "\n    Applying source " << source << "\n";
        const Labels selected = is_face ? select_faces(source, src, info) : select_cells(source, src, info);
        if (action == "new") result = selected;
        else if (action == "add") result = set_union(current, selected);
        else if (action == "subset") result = set_intersection(current, selected);
        else result = set_difference(current, selected);
    } else if (action == "invert") {
        log << "Read " << type << " " << name << " (size " << current.size() << ")\n    Inverting\n";
        result = complement(current, n_items);
    } else if (action == "clear") {
        log << "Read " << type << " " << name << " (size " << current.size() << ")\n    Clearing\n";
        result.clear();
    }

    if (action == "remove") {
        log << "Removing " << type << " " << name << "\n";
        if (is_zone) {
            auto& zones = mesh_.cell_zones();
            zones.erase(std::remove_if(zones.begin(), zones.end(), [&](const Zone& z) { return z.name == name; }), zones.end());
            zones_changed_ = true;
        } else {
            Set& s = (is_face ? faces_ : cells_)[name];
            s = Set{};
            s.removed = s.changed = true;
        }
    } else if (is_zone) {
        if (!zone) {
            mesh_.cell_zones().push_back(Zone{name, {}, {}});
            zone = &mesh_.cell_zones().back();
        }
        zone->items = result;
        zones_changed_ = true;
        log << "    cellZoneSet " << name << " now size " << result.size() << "\n";
    } else {
        Set& s = (is_face ? faces_ : cells_)[name];
        s.items = std::move(result);
        s.changed = true;
        s.removed = false;
        log << "    " << type << " " << name << " now size " << s.items.size() << "\n";
    }

    std::vector<const Entry*> unread;
    a.collect_unread(unread);
    for (const Entry* u : unread) u->fail("unknown key '" + u->key() + "' in this action", "the keys of the action and of its source (froude help topoSet)");
}

void TopoSets::run(const Dict& dict, std::ostream& log) {
    const Entry& list = dict.at("actions");
    for (const Dict& action : read_dict_list(list, "{ name c0; type cellSet; action new; source boxToCell; box (0 0 0) (1 1 1); }")) {
        run_action(action, log);
        log << "\n";
    }
}

void TopoSets::write() const {
    auto write_sets = [&](const Sets& sets, const char* type) {
        for (const auto& [name, s] : sets) {
            if (!s.changed) continue;
            const fs::path file = dir_ / "sets" / name;
            if (s.removed) {
                std::error_code ec;
                fs::remove(file, ec);
                fs::remove(file.string() + ".gz", ec);
                continue;
            }
            fs::create_directories(file.parent_path());
            write_set_file(file, type, s.items);
        }
    };
    write_sets(cells_, "cellSet");
    write_sets(faces_, "faceSet");
    if (zones_changed_) write_zone_files(mesh_, dir_);
}

}  // namespace froude
