#pragma once
// A field's old-time level as one flat array of scalars (cells, then the boundary values patch by
// patch), the layout CrankNicolson keeps its old derivative in (private to libcore).
#include <algorithm>
#include <vector>

#include "froude/core/field/vol_field.hpp"

namespace froude::detail {

template <class T>
std::vector<scalar> flat_old_level(const VolField<T>& f, int level) {
    level = std::min(level, f.n_old_times());
    std::vector<scalar> out;
    append_flat(out, level >= 1 ? f.old_time(level) : std::span<const T>(f.cells()));
    for (std::size_t p = 0; p < f.n_patches(); ++p) append_flat(out, level >= 1 ? f.old_boundary(level, p) : f.boundary(p).values());
    return out;
}

}  // namespace froude::detail
