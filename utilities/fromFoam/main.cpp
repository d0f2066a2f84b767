// froude fromFoam: converts OpenFOAM time directories (volume fields) of a case to Froude's
// HDF5 files and the XDMF index that ParaView opens.
#include <iostream>

#include "froude/core/field/field_io.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/time_selection.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/xdmf_writer.hpp"
#include "froude/core/util/command_line.hpp"

namespace {

/// The field in `time/file`, read through the case (so its unread keys are reported).
template <class T>
froude::FieldData convert(froude::Case& run, const std::string& time, const std::string& file, const froude::PolyMesh& mesh,
                          const froude::BcRegistries& bcs) {
    froude::FieldReadOptions opts;
    opts.keep_unknown_bcs = true;
    const auto field = froude::vol_field_from_file<T>(file, run.dict(time + "/" + file), mesh, bcs, opts);
    return froude::to_field_data(field, 17);
}

}  // namespace

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(argc, argv, "fromFoam",
                                                         "Convert OpenFOAM time directories to Froude's HDF5/XDMF output.",
                                                         froude::add_time_options);
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const froude::PolyMesh mesh = froude::read_poly_mesh(run.root() / "constant" / "polyMesh");
        froude::BcRegistries bcs;
        froude::register_bcs(bcs);
        froude::write_mesh_xdmf(mesh, run.root());
        const auto times = froude::select_times(run.times(), ctx.args());
        for (const auto& [t, name] : times) {
            froude::TimeData data;
            data.time = t;
            data.time_name = name;
            for (const auto& e : std::filesystem::directory_iterator(run.root() / name)) {
                if (!e.is_regular_file()) continue;
                const std::string file = e.path().filename().string();
                if (file.ends_with(".orig") || file.ends_with("~")) continue;
                const std::string cls = froude::field_file_class(e.path());
                if (cls == "volScalarField") data.fields.push_back(convert<froude::scalar>(run, name, file, mesh, bcs));
                else if (cls == "volVectorField") data.fields.push_back(convert<froude::Vec3>(run, name, file, mesh, bcs));
                else if (cls == "volSymmTensorField") data.fields.push_back(convert<froude::SymmTensor>(run, name, file, mesh, bcs));
                else if (cls == "volTensorField") data.fields.push_back(convert<froude::Tensor>(run, name, file, mesh, bcs));
                else std::cout << "    skipping " << name << "/" << file << " (" << (cls.empty() ? "no FoamFile header" : cls) << ")\n";
            }
            std::sort(data.fields.begin(), data.fields.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
            ctx.check_inputs();
            const auto h5 = froude::write_time_h5(mesh, run.root(), data);
            std::cout << "Time = " << name << ": " << data.fields.size() << " fields -> " << h5.string() << "\n";
        }
        std::cout << "Wrote " << (run.root() / (run.name() + ".xdmf")).string() << "\n";
        return ctx.finish();
    });
}
