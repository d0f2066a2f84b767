#include "froude/core/bc/fixed_gradient.hpp"

#include "bc_common.hpp"
#include "froude/core/field/field_values.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

template <class T>
FixedGradient<T>::FixedGradient(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : FixedGradient(mesh, patch, params, cells, true) {}

template <class T>
FixedGradient<T>::FixedGradient(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells, bool gradient_required)
    : BoundaryCondition<T>(mesh, patch, params) {
    const Entry* g = gradient_required ? &params.at("gradient") : params.find("gradient");
    gradient_ = g ? read_field_values<T>(*g, this->size()) : std::vector<T>(this->size());
    this->params_.remove("gradient");
    FixedGradient<T>::evaluate(cells, {});
}

template <class T>
void FixedGradient<T>::evaluate(std::span<const T> cells, const BcContext&) {
    // value = cell + gradient / deltaCoeffs
    const auto inside = this->patch_internal(cells);
    const auto& dc = this->delta_coeffs();
    for (std::size_t i = 0; i < this->size(); ++i) this->values_[i] = inside[i] + gradient_[i] / dc[i];
}

template <class T>
BcCoeffs<T> FixedGradient<T>::value_coeffs() const {
    const auto& dc = this->delta_coeffs();
    BcCoeffs<T> c{detail::uniform<T>(this->size(), 1.0), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) c.boundary[i] = gradient_[i] / dc[i];
    return c;
}

template <class T>
BcCoeffs<T> FixedGradient<T>::gradient_coeffs() const {
    return {detail::uniform<T>(this->size(), 0.0), gradient_};
}

template <class T>
std::string FixedGradient<T>::write(int precision, bool binary) const {
    std::string key = "gradient";
    key.resize(16, ' ');
    return BoundaryCondition<T>::write(precision, binary) + "        " + key +
           write_field_values<T>(gradient_, precision, binary) + ";\n";
}

template <class T>
std::vector<double> FixedGradient<T>::restart_state() const {
    return flatten<T>(gradient_);
}

template <class T>
void FixedGradient<T>::restore_restart_state(std::span<const double> state) {
    FROUDE_REQUIRE(state.size() == gradient_.size() * static_cast<std::size_t>(n_components_v<T>),
                   this->patch().name + ": restart gradient of another size");
    gradient_ = unflatten<T>(state);
}

template class FixedGradient<scalar>;
template class FixedGradient<Vec3>;
template class FixedGradient<SymmTensor>;
template class FixedGradient<Tensor>;

}  // namespace froude
