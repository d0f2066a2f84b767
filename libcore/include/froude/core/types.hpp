#pragma once
// The small fixed-size type family used everywhere in Froude: label, scalar, Vec3, SymmTensor,
// Tensor. Component order follows OpenFOAM (xx xy xz yy yz zz for SymmTensor, row-major Tensor),
// so files written by either code read the same.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

namespace froude {

#ifdef FROUDE_LABEL64
using label = std::int64_t;
#else
using label = std::int32_t;
#endif
using scalar = double;

/// N-component value with component-wise arithmetic; the base of Vec3, SymmTensor and Tensor.
template <class Derived, int N>
struct VectorSpace {
    std::array<scalar, N> c{};

    static constexpr int n_components = N;
    constexpr scalar& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
    constexpr scalar operator[](int i) const { return c[static_cast<std::size_t>(i)]; }

    constexpr Derived& operator+=(const Derived& o) {
        for (int i = 0; i < N; ++i) c[i] += o.c[i];
        return self();
    }
    constexpr Derived& operator-=(const Derived& o) {
        for (int i = 0; i < N; ++i) c[i] -= o.c[i];
        return self();
    }
    constexpr Derived& operator*=(scalar s) {
        for (auto& x : c) x *= s;
        return self();
    }
    constexpr Derived& operator/=(scalar s) { return *this *= (1.0 / s); }
    friend constexpr Derived operator+(Derived a, const Derived& b) { return a += b; }
    friend constexpr Derived operator-(Derived a, const Derived& b) { return a -= b; }
    friend constexpr Derived operator-(Derived a) { return a *= -1.0; }
    friend constexpr Derived operator*(Derived a, scalar s) { return a *= s; }
    friend constexpr Derived operator*(scalar s, Derived a) { return a *= s; }
    friend constexpr Derived operator/(Derived a, scalar s) { return a /= s; }
    friend constexpr bool operator==(const Derived& a, const Derived& b) { return a.c == b.c; }

private:
    constexpr Derived& self() { return static_cast<Derived&>(*this); }
};

struct Vec3 : VectorSpace<Vec3, 3> {
    constexpr Vec3() = default;
    constexpr Vec3(scalar x, scalar y, scalar z) { c = {x, y, z}; }
    constexpr scalar x() const { return c[0]; }
    constexpr scalar y() const { return c[1]; }
    constexpr scalar z() const { return c[2]; }
};

struct SymmTensor : VectorSpace<SymmTensor, 6> {};
struct Tensor : VectorSpace<Tensor, 9> {};

constexpr scalar dot(const Vec3& a, const Vec3& b) {
    return a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2];
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2],
            a.c[0] * b.c[1] - a.c[1] * b.c[0]};
}
inline scalar mag(scalar a) { return std::abs(a); }
inline scalar mag(const Vec3& a) { return std::sqrt(dot(a, a)); }
constexpr scalar mag_sqr(const Vec3& a) { return dot(a, a); }

/// Outer product a b (OpenFOAM's `a*b` of two vectors): T_ij = a_i b_j.
constexpr Tensor outer(const Vec3& a, const Vec3& b) {
    Tensor t;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.c[static_cast<std::size_t>(3 * i + j)] = a.c[static_cast<std::size_t>(i)] * b.c[static_cast<std::size_t>(j)];
    return t;
}
/// Inner product d . T: (d . T)_j = sum_i d_i T_ij (OpenFOAM's `d & gradU`).
constexpr Vec3 dot(const Vec3& d, const Tensor& t) {
    Vec3 r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.c[static_cast<std::size_t>(j)] += d.c[static_cast<std::size_t>(i)] * t.c[static_cast<std::size_t>(3 * i + j)];
    return r;
}

constexpr Tensor transpose(const Tensor& t) {
    Tensor r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.c[static_cast<std::size_t>(3 * i + j)] = t.c[static_cast<std::size_t>(3 * j + i)];
    return r;
}
constexpr scalar trace(const Tensor& t) { return t.c[0] + t.c[4] + t.c[8]; }
/// OpenFOAM's dev2: A - (2/3) tr(A) I.
constexpr Tensor dev2(Tensor t) {
    const scalar d = 2.0 / 3.0 * trace(t);
    t.c[0] -= d;
    t.c[4] -= d;
    t.c[8] -= d;
    return t;
}

/// OpenFOAM's dev: A - (1/3) tr(A) I.
constexpr Tensor dev(Tensor t) {
    const scalar d = trace(t) / 3.0;
    t.c[0] -= d;
    t.c[4] -= d;
    t.c[8] -= d;
    return t;
}
/// OpenFOAM's twoSymm: A + A^T.
constexpr Tensor two_symm(const Tensor& t) { return t + transpose(t); }
/// OpenFOAM's symm: (A + A^T) / 2.
constexpr Tensor symm(const Tensor& t) { return 0.5 * (t + transpose(t)); }
/// OpenFOAM's skew: (A - A^T) / 2.
constexpr Tensor skew(const Tensor& t) { return 0.5 * (t - transpose(t)); }
/// Double inner product A && B = sum_ij A_ij B_ij.
constexpr scalar double_dot(const Tensor& a, const Tensor& b) {
    scalar s = 0;
    for (std::size_t i = 0; i < 9; ++i) s += a.c[i] * b.c[i];
    return s;
}
constexpr scalar mag_sqr(const Tensor& t) { return double_dot(t, t); }

/// The gradient's value type: grad of a scalar is a vector, of a vector a tensor (d_i u_j).
template <class T> struct GradType;
template <> struct GradType<double> { using type = Vec3; };
template <> struct GradType<Vec3> { using type = Tensor; };
template <class T>
using grad_t = typename GradType<T>::type;

/// a b for a vector a and a value b: a*b (scalar b) or the outer product (vector b).
constexpr Vec3 outer(const Vec3& a, scalar b) { return a * b; }

/// Number of scalar components of a field value type.
template <class T>
inline constexpr int n_components_v = T::n_components;
template <>
inline constexpr int n_components_v<scalar> = 1;
template <>
inline constexpr int n_components_v<label> = 1;

/// Component access that also works for scalar.
template <class T>
constexpr scalar& component(T& v, int i) {
    if constexpr (std::is_same_v<T, scalar>) {
        return v;
    } else {
        return v[i];
    }
}
template <class T>
constexpr scalar component(const T& v, int i) {
    if constexpr (std::is_same_v<T, scalar>) {
        return v;
    } else {
        return v[i];
    }
}

/// Values of any value type appended to a flat array of their components (restart arrays, kept
/// derivatives), and the whole span flattened; unflatten() is the inverse.
template <class T>
void append_flat(std::vector<scalar>& out, std::span<const T> v) {
    for (const T& x : v)
        for (int c = 0; c < n_components_v<T>; ++c) out.push_back(component(x, c));
}
template <class T>
std::vector<scalar> flatten(std::span<const T> v) {
    std::vector<scalar> out;
    out.reserve(v.size() * static_cast<std::size_t>(n_components_v<T>));
    append_flat(out, v);
    return out;
}
template <class T>
std::vector<T> unflatten(std::span<const scalar> v) {
    constexpr auto nc = static_cast<std::size_t>(n_components_v<T>);
    std::vector<T> out(v.size() / nc);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t c = 0; c < nc; ++c) component(out[i], static_cast<int>(c)) = v[nc * i + c];
    return out;
}

/// OpenFOAM's name of the value type, as it appears in `List<vector>` and field classes.
template <class T> constexpr std::string_view foam_type_name();
template <> constexpr std::string_view foam_type_name<scalar>() { return "scalar"; }
template <> constexpr std::string_view foam_type_name<label>() { return "label"; }
template <> constexpr std::string_view foam_type_name<Vec3>() { return "vector"; }
template <> constexpr std::string_view foam_type_name<SymmTensor>() { return "symmTensor"; }
template <> constexpr std::string_view foam_type_name<Tensor>() { return "tensor"; }

template <class T>
constexpr T zero_value() { return T{}; }

}  // namespace froude
