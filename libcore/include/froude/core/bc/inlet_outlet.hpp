#pragma once
// inletOutlet: fixed value `inletValue` where the flux enters (phi < 0), zero gradient where it leaves;
// OpenFOAM's mixed condition with valueFraction = 1 - pos0(phi).
#include "froude/core/bc/mixed.hpp"

namespace froude {

template <class T>
class InletOutlet : public Mixed<T> {
public:
    InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    /// Unlike plain mixed conditions, OpenFOAM's inletOutlet takes assigned values (so HbyA is
    /// not forced to U here).
    bool assignable() const override { return true; }

protected:
    /// The value `value_key` is fixed where the flux leaves (`fixed_on_outflow`) or enters.
    InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells, const char* value_key,
                bool fixed_on_outflow);

    bool fixed_on_outflow_ = false;
};

extern template class InletOutlet<scalar>;
extern template class InletOutlet<Vec3>;
extern template class InletOutlet<SymmTensor>;
extern template class InletOutlet<Tensor>;

}  // namespace froude
