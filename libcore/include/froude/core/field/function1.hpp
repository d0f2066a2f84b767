#pragma once
// Functions of time, as OpenFOAM's Function1: constant, table (linear interpolation, clamped),
// sine (amplitude sin(2 pi f (t - t0)) scale + level), the scalar ramps linearRamp,
// quadraticRamp, halfCosineRamp, quarterSineRamp, quarterCosineRamp (start, duration), and
// scale (scale(t) * value(t)). Read from `key <type> args;`, `key value;`, `key <type>;
// keyCoeffs { ... }` or `key { type <type>; ... }`.
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/types.hpp"

namespace froude {

template <class T>
class Function1 {
public:
    virtual ~Function1() = default;
    virtual T value(double t) const = 0;
    /// The entry text that reads back as this function (after the key).
    virtual std::string write() const = 0;
};

/// Reads the Function1 named by `key` in `dict`.
template <class T>
std::unique_ptr<Function1<T>> read_function1(const Dict& dict, const std::string& key);

/// Names of the Function1 types (for help and errors).
std::vector<std::string> function1_types();

extern template std::unique_ptr<Function1<scalar>> read_function1(const Dict&, const std::string&);
extern template std::unique_ptr<Function1<Vec3>> read_function1(const Dict&, const std::string&);
extern template std::unique_ptr<Function1<SymmTensor>> read_function1(const Dict&, const std::string&);
extern template std::unique_ptr<Function1<Tensor>> read_function1(const Dict&, const std::string&);

}  // namespace froude
