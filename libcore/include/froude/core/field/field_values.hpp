#pragma once
// Field values in OpenFOAM's entry syntax: `uniform v` or `nonuniform List<T> N (...)` (ASCII or
// binary), read with the expected size checked and written back in the file's format.
#include <span>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"

namespace froude {

/// Values of an entry such as internalField or value: `uniform v` gives n copies; a nonuniform
/// list must have exactly n items. InputError naming the entry otherwise.
template <class T>
std::vector<T> read_field_values(const Entry& e, std::size_t n);

/// `uniform v` when every value is equal, else `nonuniform List<T> N(...)`.
template <class T>
std::string write_field_values(std::span<const T> values, int precision, bool binary);

/// One value in OpenFOAM syntax: `1.5` or `(1 0 0)`.
template <class T>
std::string write_value(const T& v, int precision);

}  // namespace froude
