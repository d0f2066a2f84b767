// froude checkMesh: mesh statistics and quality as OpenFOAM's checkMesh reports them; exits
// non-zero on a failed mesh, naming the worst cells and faces.
#include <iostream>

#include "froude/core/io/run_context.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/xdmf_writer.hpp"
#include "froude/core/util/command_line.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "checkMesh", "Check the mesh in constant/polyMesh: statistics, topology and geometric quality.",
            [](froude::CommandLine& cl) { cl.flag("writeXdmf", "also write the XDMF/HDF5 view of the mesh"); });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const auto dir = run.root() / "constant" / "polyMesh";
        std::cout << "Reading mesh from " << dir.string() << "\n\n";
        const froude::PolyMesh mesh = froude::read_poly_mesh(dir);
        const froude::MeshCheckReport report = froude::check_mesh(mesh);
        std::cout << froude::format_check_report(mesh, report) << "\n";
        if (ctx.args().has("writeXdmf")) froude::write_mesh_xdmf(mesh, run.root());
        ctx.finish();
        return report.ok() ? 0 : 1;
    });
}
