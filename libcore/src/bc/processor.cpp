#include "froude/core/bc/processor.hpp"

namespace froude {

template <class T>
Processor<T>::Processor(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : CoupledBoundary<T>(mesh, patch, params), comm_(Communicator::world()) {
    neighbour_rank_ = processor_neighbour(this->patch(), comm_);
    if (const Entry* v = params.find("value")) v->mark_read();  // recomputed from the cells on both sides
    const std::vector<Vec3> centres = exchange(mesh.cell_centres());
    this->set_geometry(centres);
    this->set_neighbour(cells, exchange(cells));
}

template class Processor<scalar>;
template class Processor<Vec3>;
template class Processor<SymmTensor>;
template class Processor<Tensor>;

}  // namespace froude
