#pragma once
// What `-parallel` changes for a solver (`mpirun -np N froude flow -parallel`): the processes of
// MPI_COMM_WORLD each work in their processor<rank>/ directory of a decomposed case, only rank 0
// writes the log, and an error on any rank stops them all, printed with the rank that failed.
#include "froude/core/io/run_context.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

/// Declares -parallel on a solver's command line.
void add_parallel_option(CommandLine& cl);

/// The communicator the run's operators reduce over: with -parallel the world (after the checks:
/// numberOfSubdomains of system/decomposeParDict equals the rank count, processor<rank>/ exists),
/// else Communicator::self().
const Communicator& start_parallel(RunContext& run);

/// True once any process has received SIGINT/SIGTERM (collective: every process asks each step),
/// so that all stop after the same time step.
bool stop_requested(const Communicator& comm);

}  // namespace froude
