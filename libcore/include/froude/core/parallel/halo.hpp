#pragma once
// Halo exchange across processor patches: for every processor patch of this rank's mesh (as
// decomposePar writes it: type processor, myProcNo, neighbProcNo), the values of the cells on the
// other side of its faces. The partner patch lists the same faces in the same order, so each side
// sends its own cells' values face by face and receives the other side's.
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

/// The rank across processor patch `p` (its neighbProcNo); InputError if the patch does not
/// belong to this rank of `comm` or faces a rank the run does not have.
int processor_neighbour(const Patch& p, const Communicator& comm);

/// The values of the cells across processor patch `p` (shared with rank `neighbour`): one
/// pairwise exchange, face by face.
template <class T>
std::vector<T> exchange_across(const PolyMesh& mesh, const Patch& p, int neighbour, const Communicator& comm, std::span<const T> cells);

class Halo {
public:
    /// InputError if a processor patch's myProcNo is not this rank (the mesh of another processor).
    Halo(const PolyMesh& mesh, const Communicator& comm);

    /// Indices (into mesh.patches()) of the processor patches, and the rank across each.
    const std::vector<label>& patches() const { return patches_; }
    const std::vector<int>& neighbours() const { return neighbours_; }

    /// The neighbouring cells' values across each processor patch (in patches() order, face by face).
    template <class T>
    std::vector<std::vector<T>> exchange(std::span<const T> cells) const;

private:
    const PolyMesh& mesh_;
    const Communicator& comm_;
    std::vector<label> patches_;
    std::vector<int> neighbours_;
};

}  // namespace froude
