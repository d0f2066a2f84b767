#pragma once
// Helpers shared by the BC implementations (private to libcore).
#include <vector>

#include "froude/core/types.hpp"

namespace froude::detail {

template <class T>
T filled(scalar v) {
    T x{};
    for (int c = 0; c < n_components_v<T>; ++c) component(x, c) = v;
    return x;
}

/// Component-wise product.
template <class T>
T cmpt_multiply(const T& a, const T& b) {
    T x{};
    for (int c = 0; c < n_components_v<T>; ++c) component(x, c) = component(a, c) * component(b, c);
    return x;
}

template <class T>
std::vector<T> uniform(std::size_t n, scalar v) {
    return std::vector<T>(n, filled<T>(v));
}

}  // namespace froude::detail
