#include "froude/core/parallel/decomposition.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/parallel/graph_partition.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// Cell centres turned by -delta about z, then about x: the small rotation OpenFOAM's geometric
/// methods apply, so that a cut through a regular mesh's cell layer takes the same cells as
/// OpenFOAM's (the top of a column first when x is cut).
std::vector<Vec3> turned_centres(const PolyMesh& mesh, scalar delta) {
    const scalar c = std::cos(delta), s = std::sin(delta);
    std::vector<Vec3> out(mesh.cell_centres().begin(), mesh.cell_centres().end());
    for (Vec3& p : out) {
        const Vec3 z(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
        p = Vec3(z.x(), c * z.y() - s * z.z(), s * z.y() + c * z.z());
    }
    return out;
}

/// How the cells left over by count / n are shared: OpenFOAM's simple gives one each to the first
/// groups, hierarchical ends group g at floor((g + 1) count / n).
enum class Remainder { first_groups, proportional };

/// Splits `cells` (sorted by component `dir` of `points`, stably) into n groups of (nearly) equal
/// count; group index of each cell into `group`.
void cut(std::vector<label>& cells, const std::vector<Vec3>& points, int dir, label n, Remainder remainder, std::vector<label>& group) {
    std::stable_sort(cells.begin(), cells.end(), [&](label a, label b) {
        return points[static_cast<std::size_t>(a)][dir] < points[static_cast<std::size_t>(b)][dir];
    });
    const auto total = static_cast<long long>(cells.size());
    const label base = static_cast<label>(total / n), extra = static_cast<label>(total % n);
    std::size_t k = 0;
    for (label g = 0; g < n; ++g) {
        const auto end = remainder == Remainder::first_groups ? static_cast<std::size_t>(k + static_cast<std::size_t>(base + (g < extra ? 1 : 0)))
                                                              : static_cast<std::size_t>((g + 1) * total / n);
        for (; k < end; ++k) group[static_cast<std::size_t>(cells[k])] = g;
    }
}

struct Cuts {
    std::array<label, 3> n{1, 1, 1};
    scalar delta = 0.001;
    std::array<int, 3> order{0, 1, 2};
};

Cuts read_cuts(const Dict& coeffs, label n_subdomains, bool with_order) {
    Cuts c;
    const Vec3 n = coeffs.get<Vec3>("n");
    label product = 1;
    for (int d = 0; d < 3; ++d) {
        if (n[d] < 1 || n[d] != std::floor(n[d])) coeffs.at("n").fail("n must hold three positive whole numbers", "e.g. n (2 2 1);");
        c.n[static_cast<std::size_t>(d)] = static_cast<label>(n[d]);
        product *= c.n[static_cast<std::size_t>(d)];
    }
    if (product != n_subdomains) {
        coeffs.at("n").fail("the product of n is " + std::to_string(product) + ", numberOfSubdomains is " + std::to_string(n_subdomains),
                            "n whose product is numberOfSubdomains");
    }
    c.delta = coeffs.get_or<scalar>("delta", 0.001);
    if (with_order) {
        const std::string order = coeffs.contains("order") ? coeffs.get<std::string>("order") : "xyz";
        std::string sorted = order;
        std::sort(sorted.begin(), sorted.end());
        if (sorted != "xyz") coeffs.at("order").fail("order must be a permutation of xyz", "xyz, xzy, yxz, yzx, zxy or zyx");
        for (std::size_t i = 0; i < 3; ++i) c.order[i] = order[i] - 'x';
    }
    return c;
}

std::vector<label> simple(const PolyMesh& mesh, const Cuts& c) {
    const auto points = turned_centres(mesh, c.delta);
    const auto n_cells = static_cast<std::size_t>(mesh.n_cells());
    std::vector<label> proc(n_cells, 0), group(n_cells, 0), cells(n_cells);
    label stride = 1;
    for (int d = 0; d < 3; ++d) {
        std::iota(cells.begin(), cells.end(), 0);
        cut(cells, points, d, c.n[static_cast<std::size_t>(d)], Remainder::first_groups, group);
        for (std::size_t i = 0; i < n_cells; ++i) proc[i] += stride * group[i];
        stride *= c.n[static_cast<std::size_t>(d)];
    }
    return proc;
}

std::vector<label> hierarchical(const PolyMesh& mesh, const Cuts& c) {
    const auto points = turned_centres(mesh, c.delta);
    const auto n_cells = static_cast<std::size_t>(mesh.n_cells());
    std::vector<label> part(n_cells, 0), group(n_cells, 0);
    label n_parts = 1;
    for (int level = 0; level < 3; ++level) {
        const int d = c.order[static_cast<std::size_t>(level)];
        const label n = c.n[static_cast<std::size_t>(d)];
        std::vector<std::vector<label>> members(static_cast<std::size_t>(n_parts));
        for (std::size_t i = 0; i < n_cells; ++i) members[static_cast<std::size_t>(part[i])].push_back(static_cast<label>(i));
        for (auto& m : members) {
            cut(m, points, d, n, Remainder::proportional, group);
            for (label cell : m) part[static_cast<std::size_t>(cell)] = part[static_cast<std::size_t>(cell)] * n + group[static_cast<std::size_t>(cell)];
        }
        n_parts *= n;
    }
    return part;
}

/// The face with its first point kept and the others reversed (OpenFOAM's reverseFace).
std::vector<label> flipped(std::span<const label> f) {
    std::vector<label> r{f[0]};
    for (std::size_t i = f.size() - 1; i > 0; --i) r.push_back(f[i]);
    return r;
}

/// The zones of the whole mesh restricted to processor p, each in increasing local order (face
/// zones: a face reversed on this processor has its flip toggled).
void split_zones(const PolyMesh& mesh, std::span<const label> cell_processor, label p, const std::vector<label>& local_cell,
                 const std::vector<label>& point_local, SubMesh& s) {
    for (const Zone& z : mesh.cell_zones()) {
        Zone part{z.name, {}, {}};
        for (label c : z.items) {
            if (cell_processor[static_cast<std::size_t>(c)] == p) part.items.push_back(local_cell[static_cast<std::size_t>(c)]);
        }
        std::sort(part.items.begin(), part.items.end());
        s.mesh.cell_zones().push_back(std::move(part));
    }
    if (!mesh.face_zones().empty()) {
        // Local faces of each whole face on this processor (with their orientation).
        std::vector<label> local_face(static_cast<std::size_t>(mesh.n_faces()), -1);
        std::vector<char> reversed(static_cast<std::size_t>(mesh.n_faces()), 0);
        for (std::size_t f = 0; f < s.face_addressing.size(); ++f) {
            const label a = s.face_addressing[f];
            local_face[static_cast<std::size_t>(std::abs(a) - 1)] = static_cast<label>(f);
            reversed[static_cast<std::size_t>(std::abs(a) - 1)] = a < 0;
        }
        for (const Zone& z : mesh.face_zones()) {
            std::vector<std::pair<label, char>> items;
            for (std::size_t i = 0; i < z.items.size(); ++i) {
                const auto w = static_cast<std::size_t>(z.items[i]);
                if (local_face[w] < 0) continue;
                const char flip = i < z.flip_map.size() ? z.flip_map[i] : 0;
                items.emplace_back(local_face[w], static_cast<char>(flip != reversed[w]));
            }
            std::sort(items.begin(), items.end());
            Zone part{z.name, {}, {}};
            for (const auto& [f, flip] : items) {
                part.items.push_back(f);
                part.flip_map.push_back(flip);
            }
            s.mesh.face_zones().push_back(std::move(part));
        }
    }
    for (const Zone& z : mesh.point_zones()) {
        Zone part{z.name, {}, {}};
        for (label v : z.items) {
            if (point_local[static_cast<std::size_t>(v)] >= 0) part.items.push_back(point_local[static_cast<std::size_t>(v)]);
        }
        std::sort(part.items.begin(), part.items.end());
        s.mesh.point_zones().push_back(std::move(part));
    }
}

}  // namespace

std::string processor_patch_name(label me, label neighbour) {
    return "procBoundary" + std::to_string(me) + "to" + std::to_string(neighbour);
}

std::vector<label> decompose(const PolyMesh& mesh, const Dict& dict) {
    const auto n_subdomains = dict.get<label>("numberOfSubdomains");
    if (n_subdomains < 1) dict.at("numberOfSubdomains").fail("numberOfSubdomains must be at least 1");
    if (n_subdomains > mesh.n_cells()) {
        dict.at("numberOfSubdomains").fail("numberOfSubdomains " + std::to_string(n_subdomains) + " exceeds the " +
                                           std::to_string(mesh.n_cells()) + " cells of the mesh");
    }
    const std::string method = dict.get_choice("method", {"simple", "hierarchical", "scotch", "metis"});
    const Dict* coeffs = dict.sub_or_null(method + "Coeffs");
    if (!coeffs) coeffs = dict.sub_or_null("coeffs");
    if (method == "scotch") return scotch_partition(mesh, n_subdomains, coeffs);
    if (method == "metis") return metis_partition(mesh, n_subdomains, coeffs);
    if (!coeffs) dict.at("method").fail("method " + method + " needs its coefficients", method + "Coeffs { n (nx ny nz); } (or coeffs)");
    const Cuts c = read_cuts(*coeffs, n_subdomains, method == "hierarchical");
    return method == "simple" ? simple(mesh, c) : hierarchical(mesh, c);
}

std::vector<SubMesh> split_mesh(const PolyMesh& mesh, std::span<const label> cell_processor, label n_processors) {
    const auto n_cells = static_cast<std::size_t>(mesh.n_cells());
    FROUDE_REQUIRE(cell_processor.size() == n_cells, "one processor per cell");
    for (const Patch& p : mesh.patches()) {
        if (p.type == "cyclic") {
            throw_file_error("constant/polyMesh/boundary", "cyclic patch '" + p.name + "': meshes with cyclic patches cannot be decomposed yet",
                             "run the case on one process");
        }
    }
    std::vector<label> local(n_cells);
    std::vector<label> count(static_cast<std::size_t>(n_processors), 0);
    for (std::size_t c = 0; c < n_cells; ++c) {
        const label p = cell_processor[c];
        FROUDE_REQUIRE(p >= 0 && p < n_processors, "processor " + std::to_string(p) + " of cell " + std::to_string(c) + " out of range");
        local[c] = count[static_cast<std::size_t>(p)]++;
    }
    for (label p = 0; p < n_processors; ++p) {
        if (count[static_cast<std::size_t>(p)] == 0) {
            throw_file_error("", "the decomposition leaves processor " + std::to_string(p) + " without cells", "use fewer subdomains");
        }
    }
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    // Faces between processors, per processor pair, in face order.
    std::vector<std::vector<std::pair<label, std::vector<label>>>> shared(static_cast<std::size_t>(n_processors));  // per p: (q, faces)
    for (std::size_t f = 0; f < n_int; ++f) {
        const label a = cell_processor[static_cast<std::size_t>(own[f])], b = cell_processor[static_cast<std::size_t>(nei[f])];
        if (a == b) continue;
        for (const auto& side : {std::pair{a, b}, std::pair{b, a}}) {
            const label me = side.first, other = side.second;  // (no structured binding: clang 14 cannot capture one)
            auto& list = shared[static_cast<std::size_t>(me)];
            auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == other; });
            if (it == list.end()) it = list.insert(list.end(), {other, {}});
            it->second.push_back(static_cast<label>(f));
        }
    }
    std::vector<SubMesh> subs;
    subs.reserve(static_cast<std::size_t>(n_processors));
    for (label p = 0; p < n_processors; ++p) {
        auto& neighbours = shared[static_cast<std::size_t>(p)];
        std::sort(neighbours.begin(), neighbours.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        SubMesh s;
        for (std::size_t c = 0; c < n_cells; ++c) {
            if (cell_processor[c] == p) s.cell_addressing.push_back(static_cast<label>(c));
        }
        std::vector<std::vector<label>> faces;
        std::vector<label> owner, neighbour;
        auto add = [&](label f, bool flip, label o) {
            const auto pts = mesh.face(f);
            faces.push_back(flip ? flipped(pts) : std::vector<label>(pts.begin(), pts.end()));
            owner.push_back(o);
            s.face_addressing.push_back(flip ? -(f + 1) : f + 1);
        };
        for (std::size_t f = 0; f < n_int; ++f) {
            if (cell_processor[static_cast<std::size_t>(own[f])] == p && cell_processor[static_cast<std::size_t>(nei[f])] == p) {
                add(static_cast<label>(f), false, local[static_cast<std::size_t>(own[f])]);
                neighbour.push_back(local[static_cast<std::size_t>(nei[f])]);
            }
        }
        std::vector<Patch> patches;
        for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
            const Patch& whole = mesh.patches()[pi];
            Patch part = whole;
            part.start = static_cast<label>(faces.size());
            for (label f = whole.start; f < whole.start + whole.size; ++f) {
                const auto o = static_cast<std::size_t>(own[static_cast<std::size_t>(f)]);
                if (cell_processor[o] == p) add(f, false, local[o]);
            }
            part.size = static_cast<label>(faces.size()) - part.start;
            patches.push_back(std::move(part));
            s.boundary_addressing.push_back(static_cast<label>(pi));
        }
        for (const auto& [q, list] : neighbours) {
            Patch proc;
            proc.name = processor_patch_name(p, q);
            proc.type = "processor";
            proc.in_groups = {"processor"};
            proc.start = static_cast<label>(faces.size());
            for (label f : list) {
                const bool mine = cell_processor[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] == p;
                const label cell = mine ? own[static_cast<std::size_t>(f)] : nei[static_cast<std::size_t>(f)];
                add(f, !mine, local[static_cast<std::size_t>(cell)]);
            }
            proc.size = static_cast<label>(list.size());
            proc.extra = {{"matchTolerance", "0.0001"}, {"transform", "unknown"}, {"myProcNo", std::to_string(p)}, {"neighbProcNo", std::to_string(q)}};
            patches.push_back(std::move(proc));
            s.boundary_addressing.push_back(-1);
        }
        // Points: those used, in the whole mesh's order.
        std::vector<label> point_local(static_cast<std::size_t>(mesh.n_points()), -1);
        for (const auto& f : faces) {
            for (label v : f) point_local[static_cast<std::size_t>(v)] = 0;
        }
        std::vector<Vec3> points;
        for (std::size_t v = 0; v < point_local.size(); ++v) {
            if (point_local[v] < 0) continue;
            point_local[v] = static_cast<label>(points.size());
            points.push_back(mesh.points()[v]);
            s.point_addressing.push_back(static_cast<label>(v));
        }
        std::vector<label> offsets{0}, labels;
        for (const auto& f : faces) {
            for (label v : f) labels.push_back(point_local[static_cast<std::size_t>(v)]);
            offsets.push_back(static_cast<label>(labels.size()));
        }
        s.mesh = PolyMesh(std::move(points), std::move(offsets), std::move(labels), std::move(owner), std::move(neighbour), std::move(patches));
        split_zones(mesh, cell_processor, p, local, point_local, s);
        subs.push_back(std::move(s));
    }
    return subs;
}

void write_sub_mesh(const SubMesh& sub, const std::filesystem::path& dir) {
    MeshWriteOptions opts;
    opts.precision = 17;
    write_poly_mesh(sub.mesh, dir, opts);
    write_label_list_file(dir / "pointProcAddressing", sub.point_addressing);
    write_label_list_file(dir / "faceProcAddressing", sub.face_addressing);
    write_label_list_file(dir / "cellProcAddressing", sub.cell_addressing);
    write_label_list_file(dir / "boundaryProcAddressing", sub.boundary_addressing);
}

SubMesh read_sub_mesh(const std::filesystem::path& dir) {
    SubMesh s;
    s.mesh = read_poly_mesh(dir);
    auto read = [&](const char* name, std::size_t expected, std::vector<label>& out) {
        const auto file = dir / name;
        if (!std::filesystem::exists(file)) throw_file_error(file.string(), "missing " + std::string(name) + " (the processor directory was not written by decomposePar)");
        out = read_label_list_file(file);
        if (out.size() != expected) {
            throw_file_error(file.string(), std::string(name) + " has " + std::to_string(out.size()) + " entries, the mesh beside it " + std::to_string(expected));
        }
    };
    read("pointProcAddressing", static_cast<std::size_t>(s.mesh.n_points()), s.point_addressing);
    read("faceProcAddressing", static_cast<std::size_t>(s.mesh.n_faces()), s.face_addressing);
    read("cellProcAddressing", static_cast<std::size_t>(s.mesh.n_cells()), s.cell_addressing);
    read("boundaryProcAddressing", s.mesh.patches().size(), s.boundary_addressing);
    return s;
}

}  // namespace froude
