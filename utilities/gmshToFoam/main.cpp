// froude gmshToFoam <file.msh>: a gmsh mesh (MSH 2.2 or 4.1, ASCII) into constant/polyMesh, as
// OpenFOAM's gmshToFoam: tetrahedra, hexahedra, prisms and pyramids; boundary triangles and
// quadrilaterals of a physical group make the patch of that name, other boundary faces the patch
// defaultFaces; volume physical groups make cell zones. Patches are of type patch: set wall,
// empty or symmetry types in constant/polyMesh/boundary afterwards (OpenFOAM's way too).
#include <filesystem>
#include <iostream>

#include "froude/core/io/run_context.hpp"
#include "froude/core/mesh/gmsh_mesh.hpp"
#include "froude/core/mesh/mesh_output.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/util/command_line.hpp"
#include "froude/core/util/error.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "gmshToFoam", "Convert a gmsh mesh (MSH 2.2 or 4.1, ASCII) to constant/polyMesh, as OpenFOAM's gmshToFoam.",
            [](froude::CommandLine& cl) { cl.argument("MSH", "the gmsh file (relative to the current directory or to the case)"); });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const std::optional<std::string> file = ctx.args().value("MSH");
        if (!file) froude::throw_file_error(run.root().string(), "no gmsh file given", "froude gmshToFoam -case DIR mesh.msh");
        std::filesystem::path path(*file);
        if (path.is_relative() && !std::filesystem::exists(path)) path = run.root() / path;
        std::cout << "Reading " << path.string() << "\n";
        const froude::PolyMesh mesh = froude::read_gmsh(path);
        const froude::MeshOutput out = froude::mesh_output(run, false, "gmshToFoam");
        ctx.check_inputs();
        std::cout << "Writing polyMesh with " << mesh.n_points() << " points, " << mesh.n_cells() << " cells, " << mesh.n_faces() << " faces ("
                  << mesh.n_internal_faces() << " internal), " << mesh.patches().size() << " patches\n";
        for (const auto& p : mesh.patches()) std::cout << "    patch " << p.name << ": " << p.size << " faces\n";
        for (const auto& z : mesh.cell_zones()) std::cout << "    cellZone " << z.name << ": " << z.items.size() << " cells\n";
        froude::write_poly_mesh(mesh, out.dir, out.options);
        return ctx.finish();
    });
}
