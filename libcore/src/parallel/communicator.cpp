#include "froude/core/parallel/communicator.hpp"

#include <mpi.h>

#include <cstdlib>

#include "froude/core/util/error.hpp"

namespace froude {

void ensure_mpi() {
    static const bool done = [] {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised) {
            MPI_Init(nullptr, nullptr);
            std::atexit([] {
                int finalised = 0;
                MPI_Finalized(&finalised);
                if (!finalised) MPI_Finalize();
            });
        }
        return true;
    }();
    (void)done;
}

Communicator::Communicator(bool mpi) : mpi_(mpi) {
    if (!mpi_) return;
    ensure_mpi();
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

const Communicator& Communicator::world() {
    static const Communicator w(true);
    return w;
}

const Communicator& Communicator::self() {
    static const Communicator s(false);
    return s;
}

namespace {
/// v reduced by `op` over MPI_COMM_WORLD.
template <class V>
V allreduce(V v, MPI_Datatype type, MPI_Op op) {
    V r{};
    MPI_Allreduce(&v, &r, 1, type, op, MPI_COMM_WORLD);
    return r;
}
}  // namespace

scalar Communicator::sum(scalar v) const { return mpi_ ? allreduce(v, MPI_DOUBLE, MPI_SUM) : v; }
long long Communicator::sum(long long v) const { return mpi_ ? allreduce(v, MPI_LONG_LONG, MPI_SUM) : v; }
scalar Communicator::max(scalar v) const { return mpi_ ? allreduce(v, MPI_DOUBLE, MPI_MAX) : v; }
scalar Communicator::min(scalar v) const { return mpi_ ? allreduce(v, MPI_DOUBLE, MPI_MIN) : v; }
bool Communicator::any(bool v) const { return mpi_ ? allreduce(v ? 1 : 0, MPI_INT, MPI_MAX) != 0 : v; }

void Communicator::sum(std::span<scalar> v) const {
    if (!mpi_) return;
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void Communicator::exchange(std::span<const int> neighbours, const std::vector<std::vector<scalar>>& send,
                            std::vector<std::vector<scalar>>& recv) const {
    FROUDE_REQUIRE(send.size() == neighbours.size() && recv.size() == neighbours.size(), "one send and one receive buffer per neighbour");
    FROUDE_REQUIRE(mpi_ || neighbours.empty(), "a serial communicator has no neighbours");
    if (neighbours.empty()) return;
    std::vector<MPI_Request> requests(2 * neighbours.size());
    constexpr int tag = 17;
    for (std::size_t i = 0; i < neighbours.size(); ++i) {
        MPI_Irecv(recv[i].data(), static_cast<int>(recv[i].size()), MPI_DOUBLE, neighbours[i], tag, MPI_COMM_WORLD, &requests[2 * i]);
        MPI_Isend(send[i].data(), static_cast<int>(send[i].size()), MPI_DOUBLE, neighbours[i], tag, MPI_COMM_WORLD, &requests[2 * i + 1]);
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

void Communicator::barrier() const {
    if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

void Communicator::abort(int code) const {
    if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

}  // namespace froude
