#pragma once
// Registration of the individual interpolation schemes (private to libcore).
#include "froude/core/schemes/interpolation/interpolation_scheme.hpp"

namespace froude::detail {

template <class T> void register_linear(InterpolationRegistry<T>& r);
template <class T> void register_upwind(InterpolationRegistry<T>& r);
template <class T> void register_linear_upwind(InterpolationRegistry<T>& r);
template <class T> void register_limited(InterpolationRegistry<T>& r);
template <class T> void register_skew_corrected(InterpolationRegistry<T>& r);

/// Upwind owner weights of faces start ... start + n: 1 where the flux leaves the owner, else 0.
template <class T> std::unique_ptr<InterpolationScheme<T>> make_upwind_scheme(std::span<const scalar> flux);
std::vector<scalar> upwind_weights(std::span<const scalar> flux, std::size_t start, std::size_t n);

/// The face flux an upwind-biased scheme needs; InputError if the term has none.
std::span<const scalar> require_flux(std::span<const scalar> flux, const TokenCursor& spec, const std::string& scheme);

}  // namespace froude::detail
