#include "froude/core/bc/inlet_outlet.hpp"

#include "froude/core/field/field_values.hpp"

namespace froude {

template <class T>
InletOutlet<T>::InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : InletOutlet(mesh, patch, params, cells, "inletValue", false) {}

template <class T>
InletOutlet<T>::InletOutlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells, const char* value_key,
                            bool fixed_on_outflow)
    : Mixed<T>(mesh, patch, params), fixed_on_outflow_(fixed_on_outflow) {
    this->ref_value_ = read_field_values<T>(params.at(value_key), this->size());
    if (const Entry* phi = params.find("phi")) phi->get<std::string>();  // flux name; the context supplies it
    // As OpenFOAM: zero gradient until a flux is known (Mixed's fractions start at zero).
    this->init_values(params, cells, false);
}

template <class T>
void InletOutlet<T>::evaluate(std::span<const T> cells, const BcContext& ctx) {
    const auto phi = ctx.patch_flux(this->patch());
    if (phi.size() == this->size()) {
        for (std::size_t i = 0; i < this->size(); ++i) this->fraction_[i] = (fixed_on_outflow_ ? phi[i] > 0 : phi[i] < 0) ? 1.0 : 0.0;
    }
    Mixed<T>::evaluate(cells, ctx);
}

template class InletOutlet<scalar>;
template class InletOutlet<Vec3>;
template class InletOutlet<SymmTensor>;
template class InletOutlet<Tensor>;

}  // namespace froude
