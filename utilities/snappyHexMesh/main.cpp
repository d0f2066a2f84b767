// froude snappyHexMesh: meshes the surfaces of system/snappyHexMeshDict into the background mesh,
// as OpenFOAM's snappyHexMesh. This first layer castellates at the background mesh's resolution
// (refinement levels 0, the DTCHull tutorial's way: refine with topoSet + refineMesh first):
// cells beyond the surfaces and cells snapping would squash are removed, the exposed faces become
// the surfaces' patches; then snapping moves those patches' points onto the surfaces (first
// version: see snapping.hpp); then layers are added where addLayersControls asks (layers.hpp).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "castellation.hpp"
#include "layers.hpp"
#include "level0_edge.hpp"
#include "snapping.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/mesh_output.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/util/command_line.hpp"
#include "snappy_settings.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "snappyHexMesh", "Mesh surfaces into a background hex mesh (system/snappyHexMeshDict), as OpenFOAM's snappyHexMesh.",
            [](froude::CommandLine& cl) {
                cl.option("dict", "FILE", "snappyHexMeshDict to read (default: system/snappyHexMeshDict)");
                cl.flag("overwrite", "write the mesh over constant/polyMesh (else into the next time directory)");
            });
        if (ctx.help_requested()) return 0;
        namespace fs = std::filesystem;
        froude::Case& run = ctx.case_dir();
        const auto t0 = std::chrono::steady_clock::now();
        auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
        const fs::path mesh_dir = run.time_root() / "constant" / "polyMesh";
        froude::PolyMesh mesh = froude::read_poly_mesh(mesh_dir);
        std::cout << "Read mesh: cells:" << mesh.n_cells() << "  faces:" << mesh.n_faces() << "  points:" << mesh.n_points() << "\n";
        const std::string dict_path = ctx.args().value("dict").value_or("system/snappyHexMeshDict");
        const froude::Dict& dict = run.dict(dict_path);
        const froude::snappy::Settings settings = froude::snappy::read_settings(dict, run.root() / "constant" / "triSurface");
        std::cout << "Read " << settings.geometry.size() << " surfaces in " << seconds() << " s\n";
        for (const auto& g : settings.geometry) {
            std::cout << "    " << g->name() << " (" << g->type() << ", " << g->regions().size() << " region(s))\n";
        }
        const froude::MeshOutput output = froude::mesh_output(run, !ctx.args().has("overwrite"), "snappyHexMesh");
        ctx.check_inputs();

        // Relative layer thicknesses refer to the starting mesh's cell size (kept beside the mesh
        // for a later run that only adds layers).
        const froude::scalar level0 = settings.castellated ? froude::snappy::shortest_edge(mesh)
                                                           : froude::snappy::read_level0_edge(mesh_dir).value_or(froude::snappy::shortest_edge(mesh));
        froude::PolyMesh result;
        if (settings.castellated) {
            std::cout << "\nCastellated mesh\n----------------\n\n";
            froude::snappy::CastellationReport report;
            result = froude::snappy::castellate(mesh, settings, std::cout, report);
            mesh = froude::PolyMesh{};  // the background mesh is not needed any more (peak memory)
            std::cout << "Castellated mesh in = " << seconds() << " s\n\n";
        } else {
            result = std::move(mesh);
        }
        if (settings.snap) {
            std::cout << "Morphing phase\n--------------\n\n";
            std::vector<froude::label> surface_patches;
            for (const auto& m : settings.surfaces) {
                for (const auto& name : m.patch_names) {
                    surface_patches.push_back(result.find_patch(name));
                    if (surface_patches.back() < 0) {
                        dict.sub("castellatedMeshControls").sub("refinementSurfaces").at(m.surface->name())
                            .fail("the mesh has no patch '" + name + "' to snap (with castellatedMesh false the mesh read must have it)");
                    }
                }
            }
            froude::snappy::SnapReport snap_report;
            froude::snappy::snap(result, settings, surface_patches, std::cout, snap_report);
            std::cout << "Mesh snapped in = " << seconds() << " s\n\n";
        }
        if (settings.add_layers) {
            std::cout << "Shrinking and layer addition phase\n----------------------------------\n\n";
            froude::snappy::LayerReport layer_report;
            froude::snappy::add_layers(result, settings, level0, std::cout, layer_report);
            std::cout << "Layers added in = " << seconds() << " s\n\n";
        }

        const froude::MeshCheckReport q = froude::check_mesh(result);
        std::cout << "\nMesh: cells:" << result.n_cells() << "  faces:" << result.n_faces() << "  points:" << result.n_points() << "\n";
        for (const auto& p : result.patches()) std::cout << "    patch " << p.name << " (" << p.type << "): " << p.size << " faces\n";
        std::cout << "Mesh quality: max non-orthogonality " << q.non_orthogonality.value << ", max skewness " << q.skewness.value
                  << (q.ok() ? " (checkMesh OK)" : " (checkMesh fails)") << "\n";
        std::cout << "Writing mesh to " << output.dir.string() << "\n";
        froude::write_poly_mesh(result, output.dir, output.options);
        froude::snappy::write_level0_edge(output.dir, level0);
        std::cout << "Finished meshing in = " << seconds() << " s\n";
        return ctx.finish();
    });
}
