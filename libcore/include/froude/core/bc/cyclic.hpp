#pragma once
// cyclic: one half of a periodic pair (constant/polyMesh/boundary: type cyclic, neighbourPatch).
// Its faces are internal faces between this half's cells and the partner half's, the partner's cell
// centres moved back by the translation between the halves; values pass unchanged (a translational
// pair: vectors and tensors need no rotation). The pairing (mesh/cyclic_pairing.hpp) matches the
// faces by their centres once, at construction.
#include "froude/core/bc/coupled.hpp"
#include "froude/core/mesh/cyclic_pairing.hpp"

namespace froude {

template <class T>
class Cyclic final : public CoupledBoundary<T> {
public:
    Cyclic(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);

    const CyclicPairing& pairing() const { return pairing_; }

    std::vector<scalar> across(std::span<const scalar> cells) const override { return gather(cells); }
    std::vector<Vec3> across(std::span<const Vec3> cells) const override { return gather(cells); }
    std::vector<SymmTensor> across(std::span<const SymmTensor> cells) const override { return gather(cells); }
    std::vector<Tensor> across(std::span<const Tensor> cells) const override { return gather(cells); }

private:
    template <class U>
    std::vector<U> gather(std::span<const U> cells) const {
        return cyclic_across(this->mesh_, pairing_, cells);
    }
    CyclicPairing pairing_;
};

extern template class Cyclic<scalar>;
extern template class Cyclic<Vec3>;
extern template class Cyclic<SymmTensor>;
extern template class Cyclic<Tensor>;

}  // namespace froude
