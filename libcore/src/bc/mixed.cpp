#include "froude/core/bc/mixed.hpp"

#include "bc_common.hpp"
#include "froude/core/field/field_values.hpp"

namespace froude {

template <class T>
Mixed<T>::Mixed(const PolyMesh& mesh, label patch, const Dict& params)
    : BoundaryCondition<T>(mesh, patch, params), ref_value_(this->size()), ref_gradient_(this->size()), fraction_(this->size(), 0.0) {}

template <class T>
Mixed<T>::Mixed(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells) : Mixed(mesh, patch, params) {
    ref_value_ = read_field_values<T>(params.at("refValue"), this->size());
    ref_gradient_ = read_field_values<T>(params.at("refGradient"), this->size());
    const Entry& f = params.at("valueFraction");
    fraction_ = read_field_values<scalar>(f, this->size());
    for (const scalar v : fraction_) {
        if (!(v >= 0 && v <= 1)) f.fail("valueFraction " + std::to_string(v) + " is outside [0, 1]", "values between 0 (gradient) and 1 (value)");
    }
    evaluate(cells, {});
}

template <class T>
void Mixed<T>::evaluate(std::span<const T> cells, const BcContext&) {
    const auto inside = this->patch_internal(cells);
    const auto& dc = this->delta_coeffs();
    for (std::size_t i = 0; i < this->size(); ++i) {
        this->values_[i] = fraction_[i] * ref_value_[i] + (1 - fraction_[i]) * (inside[i] + ref_gradient_[i] / dc[i]);
    }
}

template <class T>
BcCoeffs<T> Mixed<T>::value_coeffs() const {
    const auto& dc = this->delta_coeffs();
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = detail::filled<T>(1 - fraction_[i]);
        c.boundary[i] = fraction_[i] * ref_value_[i] + (1 - fraction_[i]) * ref_gradient_[i] / dc[i];
    }
    return c;
}

template <class T>
BcCoeffs<T> Mixed<T>::gradient_coeffs() const {
    const auto& dc = this->delta_coeffs();
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = detail::filled<T>(-fraction_[i] * dc[i]);
        c.boundary[i] = fraction_[i] * dc[i] * ref_value_[i] + (1 - fraction_[i]) * ref_gradient_[i];
    }
    return c;
}

template class Mixed<scalar>;
template class Mixed<Vec3>;
template class Mixed<SymmTensor>;
template class Mixed<Tensor>;

}  // namespace froude
