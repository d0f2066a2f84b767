// froude toFoam: writes Froude's HDF5 output back as OpenFOAM ASCII time directories, so that
// OpenFOAM's tools and ParaView's OpenFOAM reader work on Froude results.
#include <iostream>

#include "froude/core/field/field_io.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/time_selection.hpp"
#include "froude/core/output/xdmf_writer.hpp"
#include "froude/core/util/command_line.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(argc, argv, "toFoam",
                                                         "Write Froude's HDF5 output as OpenFOAM ASCII time directories.",
                                                         froude::add_time_options);
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        int precision = 6;
        if (run.has_file("system/controlDict")) {
            precision = run.dict("system/controlDict").get_or<froude::label>("writePrecision", 6);
            run.dict("system/controlDict").mark_all_read();
        }
        std::vector<std::pair<double, std::string>> available;
        for (const auto& [t, file] : froude::list_time_h5(run.root())) available.emplace_back(t, file.stem().string());
        const auto times = froude::select_times(available, ctx.args());
        if (times.empty()) std::cout << "No Froude output in " << froude::output_dir(run.root()).string() << "\n";
        for (const auto& [t, name] : times) {
            const froude::TimeData data = froude::read_time_h5(froude::output_dir(run.root()) / (name + ".h5"));
            for (const auto& f : data.fields) {
                froude::write_file_atomic(run.root() / data.time_name / f.name, froude::write_field_data(f, data.time_name, precision, false));
            }
            std::cout << "Time = " << data.time_name << ": wrote " << data.fields.size() << " fields\n";
        }
        return ctx.finish();
    });
}
