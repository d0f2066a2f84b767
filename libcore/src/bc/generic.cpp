#include "froude/core/bc/generic.hpp"

#include "froude/core/util/error.hpp"

namespace froude {

template <class T>
Generic<T>::Generic(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : BoundaryCondition<T>(mesh, patch, params) {
    this->params_.mark_all_read();
    params.mark_all_read();
    this->init_values(params, cells, false);
}

template <class T>
BcCoeffs<T> Generic<T>::value_coeffs() const {
    throw ContractError("boundary condition '" + this->type_ + "' on patch " + this->patch().name +
                        " is not implemented by Froude (kept only for conversion)");
}

template <class T>
BcCoeffs<T> Generic<T>::gradient_coeffs() const {
    return value_coeffs();
}

template class Generic<scalar>;
template class Generic<Vec3>;
template class Generic<SymmTensor>;
template class Generic<Tensor>;

}  // namespace froude
