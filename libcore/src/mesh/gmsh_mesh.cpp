#include "froude/core/mesh/gmsh_mesh.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "froude/core/io/file_io.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// An element as read: gmsh type, physical group (0 if none), nodes (gmsh node tags).
struct Element {
    int type = 0;
    int physical = 0;
    std::vector<long> nodes;
};

/// Nodes of each gmsh element type Froude uses (others are skipped).
int node_count(int type) {
    switch (type) {
        case 2: return 3;  // triangle
        case 3: return 4;  // quadrilateral
        case 4: return 4;  // tetrahedron
        case 5: return 8;  // hexahedron
        case 6: return 6;  // prism
        case 7: return 5;  // pyramid
        default: return -1;
    }
}
bool is_cell(int type) { return type >= 4 && type <= 7; }
bool is_face(int type) { return type == 2 || type == 3; }

/// Faces of a cell in gmsh's node order (orientation fixed afterwards from the geometry).
const std::vector<std::vector<int>>& cell_faces(int type) {
    static const std::vector<std::vector<int>> tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    static const std::vector<std::vector<int>> hex{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    static const std::vector<std::vector<int>> prism{{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
    static const std::vector<std::vector<int>> pyramid{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    switch (type) {
        case 4: return tet;
        case 5: return hex;
        case 6: return prism;
        default: return pyramid;
    }
}

/// A line-oriented reader of the .msh text with positions for errors.
class MshReader {
public:
    MshReader(std::filesystem::path file, const std::string& text) : file_(std::move(file)), in_(text) {}
    bool next_line(std::string& line) {
        while (std::getline(in_, line)) {
            ++line_;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.find_first_not_of(" \t") != std::string::npos) return true;
        }
        return false;
    }
    /// The next non-empty line, split in words; an error at the end of the file.
    std::istringstream words(const char* what) {
        std::string line;
        if (!next_line(line)) fail(std::string("the file ends inside ") + what);
        return std::istringstream(line);
    }
    template <class... T>
    void read(const char* what, T&... values) {
        auto w = words(what);
        if (!((w >> values) && ...)) fail(std::string("malformed line in ") + what);
    }
    void expect(const std::string& tag) {
        std::string line;
        if (!next_line(line) || line.substr(0, tag.size()) != tag) fail("expected " + tag);
    }
    [[noreturn]] void fail(const std::string& message, const std::string& expected = {}) const {
        InputErrorInfo info;
        info.pos = {file_.string(), line_, 0};
        info.message = message;
        info.expected = expected;
        throw InputError(std::move(info));
    }
    int line() const { return line_; }

private:
    std::filesystem::path file_;
    std::istringstream in_;
    int line_ = 0;
};

struct MshData {
    std::unordered_map<long, Vec3> nodes;
    std::vector<Element> elements;
    std::map<std::pair<int, int>, std::string> names;  // (dimension, physical tag) -> name
};

void read_physical_names(MshReader& r, MshData& d) {
    long n = 0;
    r.read("$PhysicalNames", n);
    for (long i = 0; i < n; ++i) {
        auto w = r.words("$PhysicalNames");
        int dim = 0, tag = 0;
        std::string rest;
        if (!(w >> dim >> tag)) r.fail("malformed physical name", "dimension tag \"name\"");
        std::getline(w, rest);
        const auto a = rest.find('"'), b = rest.rfind('"');
        d.names[{dim, tag}] = a != std::string::npos && b > a ? rest.substr(a + 1, b - a - 1) : rest;
    }
    r.expect("$EndPhysicalNames");
}

void read_v2(MshReader& r, MshData& d, const std::string& section) {
    if (section == "$Nodes") {
        long n = 0;
        r.read("$Nodes", n);
        for (long i = 0; i < n; ++i) {
            long id = 0;
            double x = 0, y = 0, z = 0;
            r.read("$Nodes", id, x, y, z);
            d.nodes[id] = Vec3{x, y, z};
        }
        r.expect("$EndNodes");
    } else {
        long n = 0;
        r.read("$Elements", n);
        for (long i = 0; i < n; ++i) {
            auto w = r.words("$Elements");
            long id = 0;
            int type = 0, ntags = 0;
            if (!(w >> id >> type >> ntags)) r.fail("malformed element", "id type ntags tags... nodes...");
            std::vector<int> tags(static_cast<std::size_t>(std::max(ntags, 0)));
            for (int& t : tags) w >> t;
            const int nn = node_count(type);
            if (nn < 0) continue;
            Element e;
            e.type = type;
            e.physical = tags.empty() ? 0 : tags[0];
            e.nodes.resize(static_cast<std::size_t>(nn));
            for (long& v : e.nodes) {
                if (!(w >> v)) r.fail("an element with too few nodes for its type " + std::to_string(type));
            }
            d.elements.push_back(std::move(e));
        }
        r.expect("$EndElements");
    }
}

/// MSH 4.1: physical tags live on entities ($Entities), nodes and elements come in entity blocks.
void read_v4(MshReader& r, MshData& d, const std::string& section, std::map<std::pair<int, int>, int>& entity_physical) {
    if (section == "$Entities") {
        long n[4] = {0, 0, 0, 0};
        r.read("$Entities", n[0], n[1], n[2], n[3]);
        for (int dim = 0; dim < 4; ++dim) {
            for (long i = 0; i < n[dim]; ++i) {
                auto w = r.words("$Entities");
                int tag = 0;
                double skip = 0;
                w >> tag;
                for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) w >> skip;  // point xyz or bounding box
                long nphys = 0;
                w >> nphys;
                int phys = 0;
                if (nphys > 0) w >> phys;  // the first physical group names the entity
                if (!w) r.fail("malformed entity");
                entity_physical[{dim, tag}] = phys;
            }
        }
        r.expect("$EndEntities");
    } else if (section == "$Nodes") {
        long blocks = 0, total = 0, lo = 0, hi = 0;
        r.read("$Nodes", blocks, total, lo, hi);
        for (long b = 0; b < blocks; ++b) {
            int dim = 0, tag = 0, parametric = 0;
            long count = 0;
            r.read("$Nodes", dim, tag, parametric, count);
            if (parametric) r.fail("parametric nodes are not supported", "a mesh saved without parametric coordinates");
            std::vector<long> ids(static_cast<std::size_t>(count));
            for (long& id : ids) r.read("$Nodes", id);
            for (const long id : ids) {
                double x = 0, y = 0, z = 0;
                r.read("$Nodes", x, y, z);
                d.nodes[id] = Vec3{x, y, z};
            }
        }
        r.expect("$EndNodes");
    } else {
        long blocks = 0, total = 0, lo = 0, hi = 0;
        r.read("$Elements", blocks, total, lo, hi);
        for (long b = 0; b < blocks; ++b) {
            int dim = 0, tag = 0, type = 0;
            long count = 0;
            r.read("$Elements", dim, tag, type, count);
            const int nn = node_count(type);
            const auto phys = entity_physical.find({dim, tag});
            for (long i = 0; i < count; ++i) {
                auto w = r.words("$Elements");
                if (nn < 0) continue;
                long id = 0;
                w >> id;
                Element e;
                e.type = type;
                e.physical = phys == entity_physical.end() ? 0 : phys->second;
                e.nodes.resize(static_cast<std::size_t>(nn));
                for (long& v : e.nodes) {
                    if (!(w >> v)) r.fail("an element with too few nodes for its type " + std::to_string(type));
                }
                d.elements.push_back(std::move(e));
            }
        }
        r.expect("$EndElements");
    }
}

MshData read_msh(const std::filesystem::path& file) {
    if (!find_file_or_gz(file)) throw_file_error(file.string(), "cannot open the gmsh file");
    MshReader r(file, read_file(file));
    MshData d;
    std::string line;
    double version = 0;
    std::map<std::pair<int, int>, int> entity_physical;
    while (r.next_line(line)) {
        if (line.rfind("$MeshFormat", 0) == 0) {
            int binary = 0, size = 0;
            r.read("$MeshFormat", version, binary, size);
            if (binary) r.fail("binary .msh files are not supported", "an ASCII file (gmsh -save with Mesh.Binary = 0)");
            if (!(version >= 2 && version < 3) && !(version >= 4.1 && version < 5)) {
                r.fail("MSH format version " + std::to_string(version) + " is not supported", "MSH 2.2 or 4.1 (gmsh -format msh22 or msh41)");
            }
            r.expect("$EndMeshFormat");
        } else if (line.rfind("$PhysicalNames", 0) == 0) {
            read_physical_names(r, d);
        } else if (line.rfind("$Entities", 0) == 0 || line.rfind("$Nodes", 0) == 0 || line.rfind("$Elements", 0) == 0) {
            const std::string section = line.substr(0, line.find_first_of(" \t") == std::string::npos ? line.size() : line.find_first_of(" \t"));
            if (version == 0) r.fail(section + " before $MeshFormat");
            if (version < 3) read_v2(r, d, section);
            else read_v4(r, d, section, entity_physical);
        } else if (line[0] == '$') {
            // Any other section ($Periodic, $NodeData, ...): skipped to its end.
            const std::string end = "$End" + line.substr(1);
            while (r.next_line(line) && line.rfind(end, 0) != 0) {
            }
        }
    }
    if (d.elements.empty()) r.fail("no elements Froude reads (tetrahedra, hexahedra, prisms, pyramids, triangles, quadrilaterals)");
    return d;
}

std::string face_key(std::vector<label> v) {
    std::sort(v.begin(), v.end());
    std::string k;
    for (const label x : v) k += std::to_string(x) + ",";
    return k;
}

}  // namespace

PolyMesh read_gmsh(const std::filesystem::path& file) {
    const MshData d = read_msh(file);
    // Points in node-tag order.
    std::vector<long> tags;
    tags.reserve(d.nodes.size());
    for (const auto& [t, x] : d.nodes) tags.push_back(t);
    std::sort(tags.begin(), tags.end());
    std::unordered_map<long, label> point_of;
    std::vector<Vec3> points;
    for (const long t : tags) {
        point_of[t] = static_cast<label>(points.size());
        points.push_back(d.nodes.at(t));
    }
    auto point = [&](long tag) {
        const auto it = point_of.find(tag);
        if (it == point_of.end()) throw_file_error(file.string(), "an element uses node " + std::to_string(tag) + ", which $Nodes does not define");
        return it->second;
    };

    // Cells and their faces, oriented out of the cell.
    struct CellFace {
        std::vector<label> pts;
        label cell;
    };
    std::vector<CellFace> faces;
    std::vector<int> cell_physical;
    for (const Element& e : d.elements) {
        if (!is_cell(e.type)) continue;
        const label c = static_cast<label>(cell_physical.size());
        cell_physical.push_back(e.physical);
        Vec3 centre{};
        for (const long n : e.nodes) centre += points[static_cast<std::size_t>(point(n))];
        centre = centre / static_cast<scalar>(e.nodes.size());
        for (const auto& f : cell_faces(e.type)) {
            CellFace cf{{}, c};
            for (const int k : f) cf.pts.push_back(point(e.nodes[static_cast<std::size_t>(k)]));
            // Outward: the area vector points away from the cell's centre.
            Vec3 fc{}, area{};
            for (const label p : cf.pts) fc += points[static_cast<std::size_t>(p)];
            fc = fc / static_cast<scalar>(cf.pts.size());
            for (std::size_t i = 0; i < cf.pts.size(); ++i) {
                area += cross(points[static_cast<std::size_t>(cf.pts[i])] - fc, points[static_cast<std::size_t>(cf.pts[(i + 1) % cf.pts.size()])] - fc);
            }
            if (dot(area, fc - centre) < 0) std::reverse(cf.pts.begin() + 1, cf.pts.end());
            faces.push_back(std::move(cf));
        }
    }
    if (cell_physical.empty()) throw_file_error(file.string(), "holds no 3-D elements (tetrahedra, hexahedra, prisms, pyramids)", "a volume mesh (gmsh -3)");

    // Boundary elements: their face's patch.
    std::unordered_map<std::string, int> boundary_physical;
    for (const Element& e : d.elements) {
        if (!is_face(e.type) || e.physical == 0) continue;
        std::vector<label> pts;
        for (const long n : e.nodes) pts.push_back(point(n));
        boundary_physical[face_key(pts)] = e.physical;
    }

    // Pair the faces: two cells share one, a face seen once is on the boundary.
    std::unordered_map<std::string, std::size_t> first;
    struct Internal {
        label owner, neighbour;
        std::size_t face;
    };
    std::vector<Internal> internal;
    std::vector<std::size_t> boundary;
    std::vector<char> paired(faces.size(), 0);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const std::string k = face_key(faces[i].pts);
        const auto [it, fresh] = first.try_emplace(k, i);
        if (fresh) continue;
        const std::size_t j = it->second;
        if (paired[j]) throw_file_error(file.string(), "a face is shared by more than two cells (a non-conforming or duplicated element)");
        paired[i] = paired[j] = 1;
        // Owner the lower cell; the face keeps its orientation out of the owner.
        const std::size_t o = faces[j].cell < faces[i].cell ? j : i;
        internal.push_back({faces[o].cell, faces[o == j ? i : j].cell, o});
    }
    for (std::size_t i = 0; i < faces.size(); ++i) {
        if (!paired[i]) boundary.push_back(i);
    }
    std::sort(internal.begin(), internal.end(), [](const Internal& a, const Internal& b) {
        return a.owner != b.owner ? a.owner < b.owner : a.neighbour < b.neighbour;
    });

    // Patches by physical group in tag order, then defaultFaces.
    std::map<int, std::vector<std::size_t>> by_group;
    std::vector<std::size_t> unnamed;
    for (const std::size_t i : boundary) {
        const auto it = boundary_physical.find(face_key(faces[i].pts));
        if (it == boundary_physical.end()) unnamed.push_back(i);
        else by_group[it->second].push_back(i);
    }
    std::vector<label> offsets{0}, labels, owner, neighbour;
    auto add = [&](std::size_t i) {
        labels.insert(labels.end(), faces[i].pts.begin(), faces[i].pts.end());
        offsets.push_back(static_cast<label>(labels.size()));
        owner.push_back(faces[i].cell);
    };
    for (const Internal& f : internal) {
        add(f.face);
        neighbour.push_back(f.neighbour);
    }
    std::vector<Patch> patches;
    auto add_patch = [&](const std::string& name, const std::vector<std::size_t>& list) {
        Patch p;
        p.name = name;
        p.type = "patch";
        p.start = static_cast<label>(owner.size());
        p.size = static_cast<label>(list.size());
        for (const std::size_t i : list) add(i);
        patches.push_back(std::move(p));
    };
    for (const auto& [tag, list] : by_group) {
        const auto n = d.names.find({2, tag});
        add_patch(n != d.names.end() ? n->second : "patch" + std::to_string(tag), list);
    }
    if (!unnamed.empty()) add_patch("defaultFaces", unnamed);

    // Only the nodes cells use (gmsh also saves geometry points and the nodes of lower-dimensional
    // elements), in their tag order.
    std::vector<label> renumber(points.size(), -1);
    for (const label p : labels) renumber[static_cast<std::size_t>(p)] = 0;
    std::vector<Vec3> used;
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (renumber[p] < 0) continue;
        renumber[p] = static_cast<label>(used.size());
        used.push_back(points[p]);
    }
    for (label& p : labels) p = renumber[static_cast<std::size_t>(p)];
    PolyMesh mesh(std::move(used), std::move(offsets), std::move(labels), std::move(owner), std::move(neighbour), std::move(patches));
    // Cell zones from the volumes' physical groups.
    std::map<int, std::vector<label>> zones;
    for (std::size_t c = 0; c < cell_physical.size(); ++c) {
        if (cell_physical[c] != 0) zones[cell_physical[c]].push_back(static_cast<label>(c));
    }
    for (const auto& [tag, cells] : zones) {
        const auto n = d.names.find({3, tag});
        mesh.cell_zones().push_back(Zone{n != d.names.end() ? n->second : "zone" + std::to_string(tag), cells, {}});
    }
    return mesh;
}

}  // namespace froude
