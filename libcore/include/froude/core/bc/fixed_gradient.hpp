#pragma once
// fixedGradient: the normal gradient is prescribed (`gradient`); face value = cell value + gradient / deltaCoeffs.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class FixedGradient : public BoundaryCondition<T> {
public:
    FixedGradient(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells);
    void evaluate(std::span<const T> cells, const BcContext& ctx) override;
    BcCoeffs<T> value_coeffs() const override;
    BcCoeffs<T> gradient_coeffs() const override;
    std::string write(int precision, bool binary) const override;
    /// The gradient, to full precision (the time directory's text rounds it).
    std::vector<double> restart_state() const override;
    void restore_restart_state(std::span<const double> state) override;

protected:
    /// For conditions that compute their gradient: `gradient` may be absent (zero then).
    FixedGradient(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells, bool gradient_required);

    std::vector<T> gradient_;
};

extern template class FixedGradient<scalar>;
extern template class FixedGradient<Vec3>;
extern template class FixedGradient<SymmTensor>;
extern template class FixedGradient<Tensor>;

}  // namespace froude
