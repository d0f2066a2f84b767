// froude decomposePar: splits the case for parallel runs as OpenFOAM's decomposePar does, reading
// system/decomposeParDict: processorN/constant/polyMesh with processor patches and the addressing
// files (the same files as OpenFOAM v1912 writes for simple and hierarchical), processorN/<time>/
// for the start time (or -time, -latestTime): volScalarField and volVectorField files; other
// files are listed and left.
#include <iostream>

#include "froude/core/field/field_io.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/io/time_selection.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/parallel/decomposition.hpp"
#include "froude/core/field/field_decomposition.hpp"
#include "froude/core/util/command_line.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "decomposePar", "Split the mesh and fields into processorN/ directories (system/decomposeParDict).",
            [](froude::CommandLine& cl) {
                froude::add_time_options(cl);
                cl.flag("force", "remove existing processor directories first");
            });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const fs::path root = run.root();
        const froude::Dict& dict = run.dict("system/decomposeParDict");
        const auto n = dict.get<froude::label>("numberOfSubdomains");
        std::vector<fs::path> existing;
        for (const auto& e : fs::directory_iterator(root)) {
            if (e.is_directory() && e.path().filename().string().rfind("processor", 0) == 0) existing.push_back(e.path());
        }
        if (!existing.empty() && !ctx.args().has("force")) {
            froude::throw_file_error(root.string(), "processor directories exist already (" + existing.front().filename().string() + ", ...)",
                                     "remove them or use -force");
        }
        for (const auto& d : existing) fs::remove_all(d);

        std::cout << "Reading mesh from " << (root / "constant" / "polyMesh").string() << "\n";
        const froude::PolyMesh mesh = froude::read_poly_mesh(root / "constant" / "polyMesh");
        const auto cell_proc = froude::decompose(mesh, dict);
        const auto subs = froude::split_mesh(mesh, cell_proc, n);
        std::cout << "\nDecomposing with method " << dict.get<std::string>("method") << " into " << n << " subdomains\n";
        for (froude::label p = 0; p < n; ++p) {
            const auto& s = subs[static_cast<std::size_t>(p)];
            froude::label shared = 0, n_interfaces = 0;
            for (std::size_t i = 0; i < s.mesh.patches().size(); ++i) {
                if (s.boundary_addressing[i] >= 0) continue;
                shared += s.mesh.patches()[i].size;
                ++n_interfaces;
            }
            std::cout << "\nProcessor " << p << "\n    Number of cells = " << s.mesh.n_cells() << "\n    Number of processor patches = " << n_interfaces
                      << "\n    Number of processor faces = " << shared << "\n";
            froude::write_sub_mesh(s, root / ("processor" + std::to_string(p)) / "constant" / "polyMesh");
        }
        // As OpenFOAM's decomposePar: the start time unless -time or -latestTime says otherwise.
        std::vector<std::pair<double, std::string>> times;
        if (ctx.args().has("time") || ctx.args().has("latestTime") || !run.has_file("system/controlDict")) {
            times = froude::select_times(run.times(), ctx.args());
        } else {
            times.push_back(run.start_time(froude::RunControl::from_dict(run.dict("system/controlDict"))));
        }
        for (const auto& [t, name] : times) {
            std::cout << "\nTime = " << name << "\n";
            for (const auto& e : fs::directory_iterator(root / name)) {
                if (!e.is_regular_file()) continue;
                const std::string field = e.path().filename().string();
                const std::string cls = froude::field_file_class(e.path());
                if (!froude::decomposable_field_class(cls)) {
                    std::cout << "    not decomposed: " << field << (cls.empty() ? "" : " (" + cls + ")") << "\n";
                    continue;
                }
                const froude::Dict file = froude::parse_dictionary(froude::read_file(e.path()), e.path().string());
                for (froude::label p = 0; p < n; ++p) {
                    froude::write_file_atomic(root / ("processor" + std::to_string(p)) / name / field,
                                              froude::decompose_field_file(file, cls, field, name, mesh, subs[static_cast<std::size_t>(p)]));
                }
                std::cout << "    " << cls << " " << field << "\n";
            }
        }
        run.dict("system/decomposeParDict").mark_all_read();
        return ctx.finish();
    });
}
