#include "froude/core/bc/coupled.hpp"

#include <algorithm>

#include "bc_common.hpp"

namespace froude {

template <class T>
void CoupledBoundary<T>::set_geometry(std::span<const Vec3> neighbour_centres) {
    const PolyMesh& mesh = this->mesh_;
    const auto start = static_cast<std::size_t>(this->patch().start);
    const std::size_t n = neighbour_centres.size();
    weights_.resize(n);
    delta_coeffs_.resize(n);
    non_orth_delta_coeffs_.resize(n);
    correction_.resize(n);
    deltas_.resize(n);
    constexpr scalar vsmall = 1e-300;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t f = start + i;
        const Vec3& CP = mesh.cell_centres()[static_cast<std::size_t>(mesh.owner()[f])];
        const Vec3& Sf = mesh.face_areas()[f];
        const Vec3& Cf = mesh.face_centres()[f];
        // As PolyMesh's internal-face weights and FvContext's delta coefficients.
        const scalar d_own = std::abs(dot(Sf, Cf - CP));
        const scalar d_nei = std::abs(dot(Sf, neighbour_centres[i] - Cf));
        weights_[i] = d_own + d_nei > vsmall ? d_nei / (d_own + d_nei) : 0.5;
        const Vec3 d = neighbour_centres[i] - CP;
        const Vec3 nf = Sf / mesh.face_mag_areas()[f];
        deltas_[i] = d;
        delta_coeffs_[i] = 1.0 / mag(d);
        non_orth_delta_coeffs_[i] = 1.0 / std::max(dot(nf, d), 0.05 * mag(d));
        correction_[i] = nf - d * non_orth_delta_coeffs_[i];
    }
}

template <class T>
void CoupledBoundary<T>::set_neighbour(std::span<const T> cells, std::vector<T> neighbour) {
    neighbour_ = std::move(neighbour);
    const std::vector<T> P = this->patch_internal(cells);
    for (std::size_t i = 0; i < P.size(); ++i) this->values_[i] = weights_[i] * P[i] + (1 - weights_[i]) * neighbour_[i];
}

template <class T>
void CoupledBoundary<T>::evaluate(std::span<const T> cells, const BcContext&) {
    set_neighbour(cells, across(cells));
}

template <class T>
BcCoeffs<T> CoupledBoundary<T>::value_coeffs() const {
    BcCoeffs<T> c{std::vector<T>(weights_.size()), std::vector<T>(weights_.size())};
    for (std::size_t i = 0; i < weights_.size(); ++i) {
        c.internal[i] = detail::filled<T>(weights_[i]);
        c.boundary[i] = detail::filled<T>(1 - weights_[i]);
    }
    return c;
}

template <class T>
BcCoeffs<T> CoupledBoundary<T>::gradient_coeffs(bool non_orthogonal) const {
    const auto dc = delta_coeffs(non_orthogonal);
    BcCoeffs<T> c{std::vector<T>(dc.size()), std::vector<T>(dc.size())};
    for (std::size_t i = 0; i < dc.size(); ++i) {
        c.internal[i] = detail::filled<T>(-dc[i]);
        c.boundary[i] = detail::filled<T>(dc[i]);
    }
    return c;
}

template <class T>
std::vector<T> CoupledBoundary<T>::sn_grad(std::span<const T> cells, bool non_orthogonal) const {
    const auto dc = delta_coeffs(non_orthogonal);
    const std::vector<T> P = this->patch_internal(cells);
    std::vector<T> s(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) s[i] = dc[i] * (neighbour_[i] - P[i]);
    return s;
}

template class CoupledBoundary<scalar>;
template class CoupledBoundary<Vec3>;
template class CoupledBoundary<SymmTensor>;
template class CoupledBoundary<Tensor>;

}  // namespace froude
