#pragma once
// The processes of a run and what they say to each other: rank, size, global reductions and the
// exchange of buffers with neighbouring ranks. Under `mpirun ... -parallel` this is MPI_COMM_WORLD;
// a serial run uses self(): one process, every reduction the identity, MPI never started for it
// (hypre may start it for itself). MPI stays private to libcore: this header is the whole interface.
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
    /// This process alone, without MPI: what a serial run's operators reduce over.
    static const Communicator& self();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }
    bool parallel() const { return mpi_; }

    scalar sum(scalar v) const;
    long long sum(long long v) const;
    scalar max(scalar v) const;
    scalar min(scalar v) const;
    /// True if `v` is true on any process.
    bool any(bool v) const;
    /// Element-wise sum over the processes, in place.
    void sum(std::span<scalar> v) const;

    /// Sends send[i] to rank neighbours[i] and receives recv[i] from it (recv[i] sized by the
    /// caller: the sizes both sides agree on). All pairs at once, then waits.
    void exchange(std::span<const int> neighbours, const std::vector<std::vector<scalar>>& send, std::vector<std::vector<scalar>>& recv) const;

    void barrier() const;

    /// Ends every process of the run with exit status `code` (after this rank has reported why).
    [[noreturn]] void abort(int code) const;

private:
    explicit Communicator(bool mpi);
    bool mpi_ = false;
    int rank_ = 0, size_ = 1;
};

}  // namespace froude
