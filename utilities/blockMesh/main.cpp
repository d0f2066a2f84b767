// froude blockMesh: writes constant/polyMesh from system/blockMeshDict, numbered as OpenFOAM's
// blockMesh numbers it, and an XDMF view of the mesh for ParaView.
#include <algorithm>
#include <iostream>

#include "froude/core/io/run_context.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/mesh_output.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/xdmf_writer.hpp"
#include "froude/core/util/command_line.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "blockMesh", "Generate a hexahedral block mesh from system/blockMeshDict.", [](froude::CommandLine& cl) {
                cl.option("dict", "FILE", "blockMeshDict to read (default: system/blockMeshDict)");
                cl.flag("noXdmf", "do not write the XDMF/HDF5 view of the mesh");
            });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const std::string dict_path = ctx.args().value("dict").value_or("system/blockMeshDict");
        std::cout << "Creating block mesh from \"" << dict_path << "\"\n";
        const froude::Dict& dict = run.dict(dict_path);
        const froude::MeshOutput out = froude::mesh_output(run, false, "blockMesh");
        const froude::PolyMesh mesh = froude::block_mesh(dict);
        ctx.check_inputs();
        std::cout << "Writing polyMesh with " << mesh.n_points() << " points, " << mesh.n_cells() << " cells, "
                  << mesh.n_faces() << " faces (" << mesh.n_internal_faces() << " internal), "
                  << mesh.patches().size() << " patches\n";
        for (const auto& p : mesh.patches()) {
            std::cout << "    patch " << p.name << " (" << p.type << "): " << p.size << " faces\n";
        }
        froude::write_poly_mesh(mesh, out.dir, out.options);
        if (!ctx.args().has("noXdmf")) {
            const auto xdmf = froude::write_mesh_xdmf(mesh, run.root());
            std::cout << "Wrote " << xdmf.string() << " (open it in ParaView)\n";
        }
        return ctx.finish();
    });
}
