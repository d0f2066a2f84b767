#include "froude/core/parallel/parallel_run.hpp"

#include <string>

#include "froude/core/util/error.hpp"

namespace froude {

void add_parallel_option(CommandLine& cl) {
    cl.flag("parallel", "run a decomposed case: one MPI rank per processorN directory (mpirun -np N ... -parallel)");
}

const Communicator& start_parallel(RunContext& run) {
    if (!run.args().has("parallel")) return Communicator::self();
    const Communicator& comm = Communicator::world();
    RunContext::install_stop_handlers();  // MPI's start-up replaced them
    set_error_exit([](int code) { Communicator::world().abort(code); }, comm.size() > 1 ? "[rank " + std::to_string(comm.rank()) + "] " : "");
    if (!comm.master()) run.log().silence();
    run.log().hide_progress();  // mpirun's output is not the user's terminal
    Case& cs = run.case_dir();
    const Dict& decompose = cs.dict("system/decomposeParDict");
    decompose.mark_all_read();  // the method is decomposePar's business
    const Entry& n = decompose.at("numberOfSubdomains");
    if (n.get<label>() != comm.size()) {
        n.fail("numberOfSubdomains is " + std::to_string(n.get<label>()) + " but the run has " + std::to_string(comm.size()) + " MPI rank(s)",
               "mpirun -np " + std::to_string(n.get<label>()) + " (or decomposePar again for " + std::to_string(comm.size()) + ")");
    }
    cs.use_processor_directory(comm.rank());
    return comm;
}

bool stop_requested(const Communicator& comm) { return comm.any(RunContext::stop_requested()); }

}  // namespace froude
