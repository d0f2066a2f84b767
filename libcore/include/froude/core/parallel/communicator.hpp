#pragma once
// The processes of a run and what they say to each other: rank, size, global reductions and the
// exchange of buffers with neighbouring ranks. Under mpirun this is MPI_COMM_WORLD; a serial run
// is one process and never starts MPI unless something else (hypre) needs it. MPI stays private
// to libcore: this header is the whole interface.
#include <span>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

/// Starts MPI once (a singleton process without mpirun) and finalises it at exit; called by the
/// communicator and by the hypre solvers.
void ensure_mpi();

class Communicator {
public:
    /// All processes of the run (starts MPI).
    static const Communicator& world();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }

    scalar sum(scalar v) const;
    long long sum(long long v) const;
    scalar max(scalar v) const;
    scalar min(scalar v) const;
    /// Element-wise sum over the processes, in place.
    void sum(std::span<scalar> v) const;

    /// Sends send[i] to rank neighbours[i] and receives recv[i] from it (recv[i] sized by the
    /// caller: the sizes both sides agree on). All pairs at once, then waits.
    void exchange(std::span<const int> neighbours, const std::vector<std::vector<scalar>>& send, std::vector<std::vector<scalar>>& recv) const;

    void barrier() const;

private:
    Communicator();
    int rank_ = 0, size_ = 1;
};

}  // namespace froude
