#include "froude/core/bc/cyclic.hpp"

namespace froude {

template <class T>
Cyclic<T>::Cyclic(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : CoupledBoundary<T>(mesh, patch, params), pairing_(cyclic_pairing(mesh, patch)) {
    if (const Entry* v = params.find("value")) v->mark_read();  // recomputed from the cells on both sides
    this->set_geometry(cyclic_neighbour_centres(mesh, pairing_));
    this->set_neighbour(cells, gather(cells));
}

template class Cyclic<scalar>;
template class Cyclic<Vec3>;
template class Cyclic<SymmTensor>;
template class Cyclic<Tensor>;

}  // namespace froude
