#include "froude/core/bc/calculated.hpp"

#include "froude/core/util/error.hpp"

namespace froude {

template <class T>
Calculated<T>::Calculated(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : BoundaryCondition<T>(mesh, patch, params) {
    this->init_values(params, cells, false);
}

template <class T>
void Calculated<T>::evaluate(std::span<const T>, const BcContext&) {}

template <class T>
BcCoeffs<T> Calculated<T>::value_coeffs() const {
    throw ContractError("a 'calculated' boundary condition (patch " + this->patch().name +
                        ") has no implicit coefficients: the field is not solved for");
}

template <class T>
BcCoeffs<T> Calculated<T>::gradient_coeffs() const {
    return value_coeffs();
}

template <class T>
std::vector<T> Calculated<T>::sn_grad(std::span<const T> cells) const {
    std::vector<T> s = this->patch_internal(cells);
    const auto& dc = this->delta_coeffs();
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = (this->values_[i] - s[i]) * dc[i];
    return s;
}

template class Calculated<scalar>;
template class Calculated<Vec3>;
template class Calculated<SymmTensor>;
template class Calculated<Tensor>;

}  // namespace froude
