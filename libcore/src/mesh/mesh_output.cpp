#include "froude/core/mesh/mesh_output.hpp"

#include <algorithm>

#include "froude/core/io/run_control.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

MeshOutput mesh_output(Case& run, bool next_time, const std::string& tool) {
    MeshOutput out;
    out.options.precision = 10;
    out.dir = run.time_root() / "constant" / "polyMesh";
    if (!run.has_file("system/controlDict")) {
        if (next_time) throw_file_error((run.root() / "system/controlDict").string(), tool + " without -overwrite writes to the next time and needs the controlDict", "give -overwrite");
        return out;
    }
    const Dict& control = run.dict("system/controlDict");
    const auto rc = RunControl::from_dict(control);  // validated as a solver would
    out.options.binary = rc.write_binary;
    out.options.precision = std::max(10, rc.write_precision);
    out.options.compress = rc.write_compression;
    if (next_time) out.dir = run.time_root() / rc.time_name(run.start_time(rc).first + rc.delta_t) / "polyMesh";
    control.mark_all_read();
    return out;
}

}  // namespace froude
