// froude checkMesh: mesh statistics and quality as OpenFOAM's checkMesh reports them; exits
// non-zero on a failed mesh, naming the worst cells and faces.
#include <iostream>

#include "froude/core/io/case.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/xdmf_writer.hpp"
#include "froude/core/util/command_line.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        froude::CommandLine cl("checkMesh", "Check the mesh in constant/polyMesh: statistics, topology and geometric quality.");
        cl.flag("writeXdmf", "also write the XDMF/HDF5 view of the mesh");
        if (!cl.parse(argc, argv)) return 0;
        froude::Case run(cl.case_dir());
        const auto dir = run.root() / "constant" / "polyMesh";
        std::cout << "Reading mesh from " << dir.string() << "\n\n";
        const froude::PolyMesh mesh = froude::read_poly_mesh(dir);
        const froude::MeshCheckReport report = froude::check_mesh(mesh);
        std::cout << froude::format_check_report(mesh, report) << "\nEnd\n";
        if (cl.has("writeXdmf")) froude::write_mesh_xdmf(mesh, run.root());
        return report.ok() ? 0 : 1;
    });
}
