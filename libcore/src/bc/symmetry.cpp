#include "froude/core/bc/symmetry.hpp"

#include "bc_common.hpp"

namespace froude {

namespace {

/// The value with its component normal to the plane removed: v - n (n.v) for vectors, the mean
/// of T and its mirror image R T R (R = I - 2 n n) for tensors, v itself for scalars.
template <class T>
T remove_normal(const T& v, const Vec3& n) {
    if constexpr (std::is_same_v<T, scalar>) {
        return v;
    } else if constexpr (std::is_same_v<T, Vec3>) {
        return v - dot(n, v) * n;
    } else {
        // Full tensor of the value (symmetric tensors expanded).
        double t[3][3];
        if constexpr (std::is_same_v<T, SymmTensor>) {
            const int map[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) t[i][j] = v[map[i][j]];
        } else {
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) t[i][j] = v[3 * i + j];
        }
        double r[3][3], rt[3][3], m[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r[i][j] = (i == j ? 1.0 : 0.0) - 2 * n[i] * n[j];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                rt[i][j] = 0;
                for (int k = 0; k < 3; ++k) rt[i][j] += r[i][k] * t[k][j];
            }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                m[i][j] = 0;
                for (int k = 0; k < 3; ++k) m[i][j] += rt[i][k] * r[k][j];
                m[i][j] = 0.5 * (m[i][j] + t[i][j]);
            }
        T out{};
        if constexpr (std::is_same_v<T, SymmTensor>) {
            out.c = {m[0][0], m[0][1], m[0][2], m[1][1], m[1][2], m[2][2]};
        } else {
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) out[3 * i + j] = m[i][j];
        }
        return out;
    }
}

/// OpenFOAM's snGradTransformDiag: |n_i| for vectors, |n_i||n_j| for tensors, 0 for scalars.
template <class T>
T transform_diag(const Vec3& n) {
    T d{};
    if constexpr (std::is_same_v<T, Vec3>) {
        for (int i = 0; i < 3; ++i) d[i] = std::abs(n[i]);
    } else if constexpr (std::is_same_v<T, SymmTensor>) {
        const int ij[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
        for (int k = 0; k < 6; ++k) d[k] = std::abs(n[ij[k][0]]) * std::abs(n[ij[k][1]]);
    } else if constexpr (std::is_same_v<T, Tensor>) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) d[3 * i + j] = std::abs(n[i]) * std::abs(n[j]);
    }
    return d;
}

}  // namespace

template <class T>
Symmetry<T>::Symmetry(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
    : BoundaryCondition<T>(mesh, patch, params) {
    // `value` (which Froude and OpenFOAM write back) is accepted and, as in OpenFOAM, not used:
    // the faces follow the cells.
    params.find("value");
    evaluate(cells, {});
}

template <class T>
void Symmetry<T>::evaluate(std::span<const T> cells, const BcContext&) {
    internal_ = this->patch_internal(cells);
    const auto& n = this->unit_normals();
    for (std::size_t i = 0; i < this->size(); ++i) this->values_[i] = remove_normal(internal_[i], n[i]);
}

template <class T>
BcCoeffs<T> Symmetry<T>::value_coeffs() const {
    // internal = 1 - D, boundary = value - internal * cell (component-wise)
    const auto& n = this->unit_normals();
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = detail::filled<T>(1.0) - transform_diag<T>(n[i]);
        c.boundary[i] = this->values_[i] - detail::cmpt_multiply(c.internal[i], internal_[i]);
    }
    return c;
}

template <class T>
BcCoeffs<T> Symmetry<T>::gradient_coeffs() const {
    // internal = -deltaCoeffs D, boundary = snGrad - internal * cell
    const auto& n = this->unit_normals();
    const auto& dc = this->delta_coeffs();
    BcCoeffs<T> c{std::vector<T>(this->size()), std::vector<T>(this->size())};
    for (std::size_t i = 0; i < this->size(); ++i) {
        c.internal[i] = -dc[i] * transform_diag<T>(n[i]);
        const T sn_grad = dc[i] * (this->values_[i] - internal_[i]);
        c.boundary[i] = sn_grad - detail::cmpt_multiply(c.internal[i], internal_[i]);
    }
    return c;
}

template class Symmetry<scalar>;
template class Symmetry<Vec3>;
template class Symmetry<SymmTensor>;
template class Symmetry<Tensor>;

}  // namespace froude
