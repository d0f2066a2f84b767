#include "froude/core/bc/zero_gradient.hpp"

#include "bc_common.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

template <class T>
ZeroGradient<T>::ZeroGradient(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : BoundaryCondition<T>(mesh, patch, params) {
    (void)params.find("value");  // accepted (OpenFOAM writes it, setFields needs it on overset patches); recomputed from the cells
    this->values_ = this->patch_internal(cells);
}

template <class T>
void ZeroGradient<T>::evaluate(std::span<const T> cells, const BcContext&) {
    this->values_ = this->patch_internal(cells);
}

template <class T>
BcCoeffs<T> ZeroGradient<T>::value_coeffs() const {
    return {detail::uniform<T>(this->size(), 1.0), detail::uniform<T>(this->size(), 0.0)};
}

template <class T>
BcCoeffs<T> ZeroGradient<T>::gradient_coeffs() const {
    return {detail::uniform<T>(this->size(), 0.0), detail::uniform<T>(this->size(), 0.0)};
}

template <class T>
std::string ZeroGradient<T>::write(int, bool) const {
    return write_dict_entries(this->params_, 2);  // as OpenFOAM: no value entry
}

template class ZeroGradient<scalar>;
template class ZeroGradient<Vec3>;
template class ZeroGradient<SymmTensor>;
template class ZeroGradient<Tensor>;

}  // namespace froude
