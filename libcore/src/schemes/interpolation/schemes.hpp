#pragma once
// Registration of the individual interpolation schemes (private to libcore).
#include "froude/core/schemes/interpolation/interpolation_scheme.hpp"

namespace froude::detail {

template <class T> void register_linear(InterpolationRegistry<T>& r);
template <class T> void register_upwind(InterpolationRegistry<T>& r);
template <class T> void register_linear_upwind(InterpolationRegistry<T>& r);
template <class T> void register_limited(InterpolationRegistry<T>& r);
template <class T> void register_skew_corrected(InterpolationRegistry<T>& r);

/// The face flux an upwind-biased scheme needs; InputError if the term has none.
std::span<const scalar> require_flux(std::span<const scalar> flux, const TokenCursor& spec, const std::string& scheme);

}  // namespace froude::detail
