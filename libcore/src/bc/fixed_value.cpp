#include "froude/core/bc/fixed_value.hpp"

#include "bc_common.hpp"

namespace froude {

template <class T>
FixedValue<T>::FixedValue(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : BoundaryCondition<T>(mesh, patch, params) {
    // Derived conditions compute their value; fixedValue itself needs it from the file.
    this->init_values(params, cells, this->type_ == "fixedValue");
}

template <class T>
void FixedValue<T>::evaluate(std::span<const T>, const BcContext&) {}

template <class T>
BcCoeffs<T> FixedValue<T>::value_coeffs() const {
    return {detail::uniform<T>(this->size(), 0.0), this->values_};
}

template <class T>
BcCoeffs<T> FixedValue<T>::gradient_coeffs() const {
    // snGrad = deltaCoeffs (value - cell)
    const auto& dc = this->delta_coeffs();
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = detail::filled<T>(-dc[i]);
        c.boundary[i] = dc[i] * this->values_[i];
    }
    return c;
}

template class FixedValue<scalar>;
template class FixedValue<Vec3>;
template class FixedValue<SymmTensor>;
template class FixedValue<Tensor>;

}  // namespace froude
