// froude reconstructPar: puts the fields of processorN/<time>/ back into <time>/ of the whole
// case (OpenFOAM's reconstructPar), through the addressing decomposePar wrote.
#include <iostream>

#include "froude/core/field/field_io.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/time_selection.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/parallel/decomposition.hpp"
#include "froude/core/field/field_decomposition.hpp"
#include "froude/core/util/command_line.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(argc, argv, "reconstructPar",
                                                         "Reassemble the fields of processorN/<time>/ into the whole case.",
                                                         froude::add_time_options);
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const fs::path root = run.root();
        froude::label n = 0;
        while (fs::is_directory(root / ("processor" + std::to_string(n)))) ++n;
        if (n == 0) froude::throw_file_error(root.string(), "no processor directories (processor0, ...) in the case", "run decomposePar first");
        if (run.has_file("system/decomposeParDict")) {
            const froude::Dict& d = run.dict("system/decomposeParDict");
            const auto expected = d.get<froude::label>("numberOfSubdomains");
            if (expected != n) {
                d.at("numberOfSubdomains").fail("numberOfSubdomains is " + std::to_string(expected) + " but the case has " + std::to_string(n) + " processor directories");
            }
            d.mark_all_read();
        }
        const froude::PolyMesh mesh = froude::read_poly_mesh(root / "constant" / "polyMesh");
        std::vector<froude::SubMesh> subs;
        for (froude::label p = 0; p < n; ++p) subs.push_back(froude::read_sub_mesh(root / ("processor" + std::to_string(p)) / "constant" / "polyMesh"));
        // Times: those of processor0 (every processor writes the same ones).
        froude::Case proc0(root / "processor0");
        const auto times = froude::select_times(proc0.times(), ctx.args());
        for (const auto& [t, name] : times) {
            std::cout << "Time = " << name << "\n";
            for (const auto& e : fs::directory_iterator(root / "processor0" / name)) {
                if (!e.is_regular_file()) continue;
                const std::string field = e.path().filename().string();
                const std::string cls = froude::field_file_class(e.path());
                if (!froude::decomposable_field_class(cls)) continue;
                std::vector<froude::Dict> files;
                for (froude::label p = 0; p < n; ++p) {
                    const fs::path f = root / ("processor" + std::to_string(p)) / name / field;
                    if (!fs::exists(f)) froude::throw_file_error(f.string(), "missing: processor0 has " + field + " at time " + name);
                    files.push_back(froude::parse_dictionary(froude::read_file(f), f.string()));
                }
                std::vector<const froude::Dict*> ptrs;
                for (const auto& f : files) ptrs.push_back(&f);
                froude::write_file_atomic(root / name / field, froude::reconstruct_field_file(ptrs, cls, field, name, mesh, subs));
                std::cout << "    " << cls << " " << field << "\n";
            }
        }
        return ctx.finish();
    });
}
