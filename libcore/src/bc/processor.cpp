#include "froude/core/bc/processor.hpp"

#include <string>

#include "froude/core/parallel/halo.hpp"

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

template <class T>
template <class U>
std::vector<U> Processor<T>::exchange(std::span<const U> cells) const {
    constexpr int n = n_components_v<U>;
    const PolyMesh& mesh = this->mesh_;
    const Patch& p = this->patch();
    std::vector<std::vector<scalar>> send(1), recv(1);
    send[0].reserve(static_cast<std::size_t>(p.size * n));
    for (label f = p.start; f < p.start + p.size; ++f) {
        const U& v = cells[static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)])];
        for (int c = 0; c < n; ++c) send[0].push_back(component(v, c));
    }
    recv[0].resize(send[0].size());
    const int nbr[1] = {neighbour_rank_};
    comm_.exchange(nbr, send, recv);
    std::vector<U> out(static_cast<std::size_t>(p.size));
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < n; ++c) component(out[i], c) = recv[0][i * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)];
    return out;
}

template class Processor<scalar>;
template class Processor<Vec3>;
template class Processor<SymmTensor>;
template class Processor<Tensor>;

}  // namespace froude
