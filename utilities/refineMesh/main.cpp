// froude refineMesh: splits the hexahedra of a cell set in two along one, two or three directions,
// as OpenFOAM's refineMesh with system/refineMeshDict:
//   set c0;                      // cellSet of constant/polyMesh/sets (all cells without it)
//   coordinateSystem global;     // globalCoeffs { tan1 (1 0 0); tan2 (0 1 0); }, normal = tan1 x tan2
//   directions (tan1 tan2);      // any of tan1, tan2, normal
// Without a refineMeshDict (or with -all and no set) every cell is split in all three directions.
// Cells are cut through their edges' midpoints (OpenFOAM's geometricCut cuts through the cell
// centre: the same points on the block meshes refineMesh is used on). The mesh is written to the
// next time directory, or over constant/polyMesh with -overwrite; the cell and face sets of
// constant/polyMesh/sets follow the cells and faces they held, and the split cells are written as
// the cellSet refinedCells. Fields are not mapped.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/mesh/hex_refinement.hpp"
#include "froude/core/mesh/mesh_output.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/util/command_line.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace {

namespace fs = std::filesystem;
using namespace froude;

/// OpenFOAM's "Mesh edge statistics": edges within 1e-3 of an axis, their count and lengths.
void print_edge_statistics(const PolyMesh& mesh) {
    struct Stat {
        long n = 0;
        double lo = 1e15, hi = -1e15;
    };
    std::array<Stat, 4> s{};
    const auto edges = mesh_edges(mesh);
    const auto P = mesh.points();
    for (const auto& [a, b] : edges) {
        const Vec3 d = P[static_cast<std::size_t>(b)] - P[static_cast<std::size_t>(a)];
        const double L = mag(d);
        std::size_t k = 3;
        for (std::size_t c = 0; c < 3; ++c) {
            if (std::abs(d[static_cast<int>(c)]) > (1 - 1e-3) * L) k = c;
        }
        ++s[k].n;
        s[k].lo = std::min(s[k].lo, L);
        s[k].hi = std::max(s[k].hi, L);
    }
    std::cout << "Mesh edge statistics:\n";
    const char* names[] = {"x aligned", "y aligned", "z aligned", "other    "};
    for (std::size_t k = 0; k < 4; ++k) {
        std::cout << "    " << names[k] << " :  number:" << s[k].n << "\tminLen:" << s[k].lo << "\tmaxLen:" << s[k].hi << "\n";
    }
    std::cout << "\n";
}

/// The sets of constant/polyMesh/sets carried over to the refined mesh: a cell's parts, a face's parts.
void map_sets(const fs::path& dir, const fs::path& out, const HexRefinement& r, label n_old_cells, label n_old_faces) {
    if (!fs::is_directory(dir)) return;
    fs::create_directories(out);
    for (const auto& e : fs::directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        std::string name = e.path().filename().string();
        if (name.size() > 3 && name.ends_with(".gz")) name.resize(name.size() - 3);
        if (name == "refinedCells") continue;
        const std::string head = read_file(e.path()).substr(0, 2000);
        const bool cells = head.find("cellSet") != std::string::npos;
        const bool faces = head.find("faceSet") != std::string::npos;
        if (!cells && !faces) continue;
        const std::vector<label> old = read_set_file(dir / name);
        const label n_old = cells ? n_old_cells : n_old_faces;
        std::vector<char> in(static_cast<std::size_t>(n_old), 0);
        for (const label i : old) {
            if (i >= 0 && i < n_old) in[static_cast<std::size_t>(i)] = 1;
        }
        const std::vector<label>& map = cells ? r.cell_map : r.face_map;
        std::vector<label> now;
        for (std::size_t i = 0; i < map.size(); ++i) {
            if (map[i] >= 0 && in[static_cast<std::size_t>(map[i])]) now.push_back(static_cast<label>(i));
        }
        if (e.path().extension() == ".gz" && dir == out) fs::remove(e.path());
        write_set_file(out / name, cells ? "cellSet" : "faceSet", now);
        std::cout << "Mapped " << (cells ? "cellSet " : "faceSet ") << name << " (" << old.size() << " -> " << now.size() << ")\n";
    }
}

/// patchLocal: per cell, `normal` from the patch's face normals carried to the cells, tan1 the
/// given vector made normal to it, tan2 = normal x tan1 (OpenFOAM's patchLocalCoeffs { patch; tan1; }).
froude::CellDirections local_directions(const froude::PolyMesh& mesh, const froude::Dict& pl, const std::vector<std::string>& words) {
    const std::string name = pl.get<std::string>("patch");
    const froude::label patch = mesh.find_patch(name);
    if (patch < 0) {
        std::string names;
        for (const froude::Patch& p : mesh.patches()) names += (names.empty() ? "" : " ") + p.name;
        pl.at("patch").fail("there is no patch '" + name + "'", "one of: " + names);
    }
    const froude::Vec3 tan1 = pl.get<froude::Vec3>("tan1");
    if (!(froude::mag(tan1) > 0)) pl.at("tan1").fail("a zero vector", "a direction along the patch, e.g. (1 0 0)");
    auto normals = std::make_shared<std::vector<froude::Vec3>>(froude::patch_normals_of_cells(mesh, patch));
    std::cout << "Local coordinate system from the normals of patch " << name << "\n     tan1   : " << froude::format_vector(tan1) << "\n";
    const froude::Patch& p = mesh.patches()[static_cast<std::size_t>(patch)];
    if (p.size > 0) {
        const froude::Vec3 s = mesh.face_areas()[static_cast<std::size_t>(p.start)];
        std::cout << "Calculated local coords for " << froude::format_vector(s / froude::mag(s)) << "\n";
    }
    std::cout << "\n";
    const bool tangents = words != std::vector<std::string>{"normal"};  // tan1 or tan2 asked for
    const froude::Entry& tan1_entry = pl.at("tan1");
    const froude::Entry& patch_entry = pl.at("patch");
    return [=, &mesh, &tan1_entry, &patch_entry](froude::label c) {
        const froude::Vec3 n = (*normals)[static_cast<std::size_t>(c)];
        const froude::Vec3 x = mesh.cell_centres()[static_cast<std::size_t>(c)];
        if (!(froude::mag(n) > 0)) patch_entry.fail("cell " + std::to_string(c) + " at " + froude::format_vector(x) + " is not connected to patch " + name, "a patch of the cells' own region");
        froude::Vec3 t1 = tan1 - n * froude::dot(tan1, n);
        if (tangents && !(froude::mag(t1) > 1e-6 * froude::mag(tan1))) {
            tan1_entry.fail("tan1 is along the patch normal at cell " + std::to_string(c) + " " + froude::format_vector(x), "a tan1 along the patch");
        }
        if (froude::mag(t1) > 0) t1 = t1 / froude::mag(t1);
        std::vector<froude::Vec3> out;
        for (const std::string& w : words) out.push_back(w == "normal" ? n : w == "tan1" ? t1 : froude::cross(n, t1));
        return out;
    };
}

}  // namespace

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "refineMesh", "Split hexahedral cells of a cell set in one, two or three directions (system/refineMeshDict), as OpenFOAM's refineMesh.",
            [](froude::CommandLine& cl) {
                cl.option("dict", "FILE", "refineMeshDict to read (default: system/refineMeshDict)");
                cl.flag("overwrite", "write the refined mesh over constant/polyMesh (else into the next time directory)");
                cl.flag("all", "split every cell, ignoring the dictionary's set");
            });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const fs::path mesh_dir = run.time_root() / "constant" / "polyMesh";
        const froude::PolyMesh mesh = froude::read_poly_mesh(mesh_dir);
        print_edge_statistics(mesh);

        const std::string dict_path = ctx.args().value("dict").value_or("system/refineMeshDict");
        const bool have_dict = run.has_file(dict_path);
        std::vector<froude::label> cells;
        std::vector<froude::Vec3> directions;
        froude::CellDirections local;  // patchLocal: each cell's own
        std::string set_name;
        if (!have_dict) {
            if (ctx.args().value("dict")) froude::throw_file_error((run.root() / dict_path).string(), "the refineMeshDict does not exist");
            std::cout << "No " << dict_path << ": splitting all cells in all three directions\n\n";
            directions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        } else {
            std::cout << "Refining according to \"" << dict_path << "\"\n\n";
            const froude::Dict& d = run.dict(dict_path);
            const std::string system = d.get_choice_or("coordinateSystem", {"global", "patchLocal"}, "global");
            const std::vector<std::string> words = d.get<std::vector<std::string>>("directions");
            for (const std::string& w : words) {
                if (w != "tan1" && w != "tan2" && w != "normal") d.at("directions").fail("unknown direction '" + w + "'", "tan1, tan2 or normal");
            }
            if (words.empty()) d.at("directions").fail("no direction to split in", "directions (tan1 tan2 normal); or a subset");
            if (system == "patchLocal") {
                local = local_directions(mesh, d.sub("patchLocalCoeffs"), words);
                if (const froude::Entry* e = d.find("globalCoeffs"); e && e->is_dict()) e->dict().mark_all_read();
            } else {
                const froude::Dict& g = d.sub("globalCoeffs");
                const froude::Vec3 tan1 = g.get<froude::Vec3>("tan1"), tan2 = g.get<froude::Vec3>("tan2");
                const froude::Vec3 normal = froude::cross(tan1, tan2);
                if (!(froude::mag(normal) > 1e-12 * froude::mag(tan1) * froude::mag(tan2))) g.at("tan2").fail("tan1 and tan2 are parallel", "two non-parallel directions");
                std::cout << "Global Coordinate system:\n     normal : " << froude::format_vector(normal / froude::mag(normal)) << "\n     tan1   : " << froude::format_vector(tan1)
                          << "\n     tan2   : " << froude::format_vector(tan2) << "\n\n";
                for (const std::string& w : words) directions.push_back(w == "tan1" ? tan1 : w == "tan2" ? tan2 : normal);
                if (const froude::Entry* e = d.find("patchLocalCoeffs"); e && e->is_dict()) e->dict().mark_all_read();
            }
            // Keys of OpenFOAM's refineMesh that change nothing here.
            for (const char* k : {"useHexTopology", "geometricCut", "writeMesh"}) {
                if (const froude::Entry* e = d.find(k)) {
                    e->mark_read();
                    if (e->is_dict()) e->dict().mark_all_read();
                }
            }
            if (const froude::Entry* e = d.find("set"); e && !ctx.args().has("all")) {
                set_name = e->get<std::string>();
                const fs::path file = mesh_dir / "sets" / set_name;
                if (!fs::exists(file) && !fs::exists(file.string() + ".gz")) e->fail("there is no cellSet '" + set_name + "' (" + file.string() + ")", "a cellSet made by topoSet");
                cells = froude::read_set_file(file);
                if (!cells.empty() && (cells.front() < 0 || cells.back() >= mesh.n_cells())) {
                    e->fail("cellSet " + set_name + " holds cells outside this mesh's 0.." + std::to_string(mesh.n_cells() - 1), "a set made for this mesh (run topoSet again)");
                }
                std::cout << "Read " << cells.size() << " cells from cellSet \"" << file.string() << "\"\n\n";
            }
        }
        if (set_name.empty()) {
            cells.resize(static_cast<std::size_t>(mesh.n_cells()));
            for (froude::label c = 0; c < mesh.n_cells(); ++c) cells[static_cast<std::size_t>(c)] = c;
        }
        const froude::MeshOutput output = froude::mesh_output(run, !ctx.args().has("overwrite"), "refineMesh");
        ctx.check_inputs();

        // patchLocal's per-cell directions checked here, so that their errors name the dictionary.
        if (local) {
            for (const froude::label c : cells) (void)local(c);
        }
        froude::HexRefinement r;
        try {
            r = local ? froude::refine_hex_cells(mesh, cells, local) : froude::refine_hex_cells(mesh, cells, directions);
        } catch (const froude::InputError& e) {
            froude::InputErrorInfo info = e.info();
            info.pos.file = set_name.empty() ? (run.root() / dict_path).string() : (mesh_dir / "sets" / set_name).string();
            info.key_path = set_name.empty() ? "" : "cellSet " + set_name;
            throw froude::InputError(std::move(info));
        }
        const fs::path& out = output.dir;
        std::cout << "Split " << cells.size() << " cells into " << r.refined_cells.size() << ": " << mesh.n_cells() << " -> "
                  << r.mesh.n_cells() << " cells\n\n";
        print_edge_statistics(r.mesh);
        std::cout << "Writing polyMesh with " << r.mesh.n_points() << " points, " << r.mesh.n_cells() << " cells, " << r.mesh.n_faces()
                  << " faces (" << r.mesh.n_internal_faces() << " internal) to " << out.string() << "\n";
        froude::write_poly_mesh(r.mesh, out, output.options);
        map_sets(mesh_dir / "sets", out / "sets", r, mesh.n_cells(), mesh.n_faces());
        fs::create_directories(out / "sets");
        froude::write_set_file(out / "sets" / "refinedCells", "cellSet", r.refined_cells);
        std::cout << "Writing refined cells (" << r.refined_cells.size() << ") to cellSet \"" << (out / "sets" / "refinedCells").string() << "\"\n";
        return ctx.finish();
    });
}
