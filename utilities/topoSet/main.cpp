// froude topoSet: runs the actions of system/topoSetDict (or -dict FILE) on the cell and face sets
// of constant/polyMesh/sets and on the mesh's cell zones, as OpenFOAM's topoSet (see topo_set.hpp
// for the actions and sources). Nothing is written unless every action succeeds.
#include <iostream>

#include "froude/core/io/run_context.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/mesh/topo_set.hpp"
#include "froude/core/util/command_line.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "topoSet", "Make cell and face sets and cell zones from system/topoSetDict, as OpenFOAM's topoSet.",
            [](froude::CommandLine& cl) { cl.option("dict", "FILE", "topoSetDict to read (default: system/topoSetDict)"); });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const std::string dict_path = ctx.args().value("dict").value_or("system/topoSetDict");
        const auto dir = run.time_root() / "constant" / "polyMesh";
        froude::PolyMesh mesh = froude::read_poly_mesh(dir);
        std::cout << "Reading " << dict_path << "\n\n";
        const froude::Dict& dict = run.dict(dict_path);
        froude::TopoSets sets(mesh, dir);
        sets.run(dict, std::cout);
        ctx.check_inputs();
        sets.write();
        return ctx.finish();
    });
}
