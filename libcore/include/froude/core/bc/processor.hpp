#pragma once
// processor: the faces this process shares with another (decomposePar's processor patches: type
// processor, myProcNo, neighbProcNo). The partner patch on the other process lists the same faces
// in the same order, so each side sends its cells' values face by face and receives the other
// side's. Construction exchanges the cell centres (for the internal-face geometry) and the cell
// values; evaluate() exchanges the values again. Both are collective: every process builds and
// evaluates its fields' processor patches in the same order.
#include "froude/core/bc/coupled.hpp"
#include "froude/core/parallel/halo.hpp"

namespace froude {

template <class T>
class Processor final : public CoupledBoundary<T> {
public:
    Processor(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);

    int neighbour_rank() const { return neighbour_rank_; }

    std::vector<scalar> across(std::span<const scalar> cells) const override { return exchange(cells); }
    std::vector<Vec3> across(std::span<const Vec3> cells) const override { return exchange(cells); }
    std::vector<SymmTensor> across(std::span<const SymmTensor> cells) const override { return exchange(cells); }
    std::vector<Tensor> across(std::span<const Tensor> cells) const override { return exchange(cells); }

private:
    template <class U>
    std::vector<U> exchange(std::span<const U> cells) const {
        return exchange_across(this->mesh_, this->patch(), neighbour_rank_, comm_, cells);
    }
    const Communicator& comm_;
    int neighbour_rank_ = -1;
};

extern template class Processor<scalar>;
extern template class Processor<Vec3>;
extern template class Processor<SymmTensor>;
extern template class Processor<Tensor>;

}  // namespace froude
