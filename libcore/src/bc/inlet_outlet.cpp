#include "froude/core/bc/inlet_outlet.hpp"

#include "bc_common.hpp"
#include "froude/core/field/field_values.hpp"

namespace froude {

template <class T>
InletOutlet<T>::InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : InletOutlet(mesh, patch, params, cells, "inletValue", false) {}

template <class T>
InletOutlet<T>::InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells, const char* value_key,
                            bool fixed_on_outflow)
    : BoundaryCondition<T>(mesh, patch, params), fixed_on_outflow_(fixed_on_outflow) {
    inlet_value_ = read_field_values<T>(params.at(value_key), this->size());
    if (const Entry* phi = params.find("phi")) phi->get<std::string>();  // flux name; the context supplies it
    fraction_.assign(this->size(), 0.0);  // as OpenFOAM: zero gradient until a flux is known
    this->init_values(params, cells, false);
}

template <class T>
void InletOutlet<T>::evaluate(std::span<const T> cells, const BcContext& ctx) {
    const auto phi = ctx.patch_flux(this->patch());
    if (phi.size() == this->size()) {
        for (std::size_t i = 0; i < this->size(); ++i) fraction_[i] = (fixed_on_outflow_ ? phi[i] > 0 : phi[i] < 0) ? 1.0 : 0.0;
    }
    const auto inside = this->patch_internal(cells);
    for (std::size_t i = 0; i < this->size(); ++i) {
        this->values_[i] = fraction_[i] * inlet_value_[i] + (1 - fraction_[i]) * inside[i];
    }
}

template <class T>
BcCoeffs<T> InletOutlet<T>::value_coeffs() const {
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = detail::filled<T>(1 - fraction_[i]);
        c.boundary[i] = fraction_[i] * inlet_value_[i];
    }
    return c;
}

template <class T>
BcCoeffs<T> InletOutlet<T>::gradient_coeffs() const {
    const auto& dc = this->delta_coeffs();
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = detail::filled<T>(-fraction_[i] * dc[i]);
        c.boundary[i] = fraction_[i] * dc[i] * inlet_value_[i];
    }
    return c;
}

template class InletOutlet<scalar>;
template class InletOutlet<Vec3>;
template class InletOutlet<SymmTensor>;
template class InletOutlet<Tensor>;

}  // namespace froude
