#include "froude/core/linear/cell_coupling.hpp"

#include <cmath>

namespace froude {

namespace {

scalar magnitude(scalar v) { return std::abs(v); }
scalar magnitude(const Vec3& v) { return std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]); }

}  // namespace

template <class T>
void interpolate_receptors(const CellCoupling& c, std::span<T> values) {
    bool chained = false;
    for (const label d : c.donors) chained = chained || c.types[static_cast<std::size_t>(d)] == CellType::interpolated;
    const int passes = chained ? 20 : 1;
    for (int pass = 0; pass < passes; ++pass) {
        scalar change = 0, size = 0;
        for (std::size_t k = 0; k < c.receptors.size(); ++k) {
            T v{};
            for (auto j = static_cast<std::size_t>(c.offsets[k]); j < static_cast<std::size_t>(c.offsets[k + 1]); ++j) {
                v += c.weights[j] * values[static_cast<std::size_t>(c.donors[j])];
            }
            T& r = values[static_cast<std::size_t>(c.receptors[k])];
            change += magnitude(v - r);
            size += magnitude(v);
            r = v;
        }
        if (change <= 1e-14 * size) break;
    }
}

template <class T>
void fill_uncovered(const CellCoupling& c, std::span<T> values) {
    for (std::size_t k = 0; k < c.uncovered.size(); ++k) {
        T v{};
        for (auto j = static_cast<std::size_t>(c.uncovered_offsets[k]); j < static_cast<std::size_t>(c.uncovered_offsets[k + 1]); ++j) {
            v += c.uncovered_weights[j] * values[static_cast<std::size_t>(c.uncovered_donors[j])];
        }
        values[static_cast<std::size_t>(c.uncovered[k])] = v;
    }
}

template <class T>
void fill_uncovered_levels(const CellCoupling& c, VolField<T>& field) {
    if (c.uncovered.empty()) return;
    fill_uncovered<T>(c, field.cells());
    for (int level = 1; level <= field.n_old_times(); ++level) {
        auto old = field.old_level(level);
        fill_uncovered<T>(c, old.cells);
        field.set_old_level(level, std::move(old));
    }
}

template void fill_uncovered_levels<scalar>(const CellCoupling&, VolField<scalar>&);
template void fill_uncovered_levels<Vec3>(const CellCoupling&, VolField<Vec3>&);
template void fill_uncovered<scalar>(const CellCoupling&, std::span<scalar>);
template void fill_uncovered<Vec3>(const CellCoupling&, std::span<Vec3>);
template void interpolate_receptors<scalar>(const CellCoupling&, std::span<scalar>);
template void interpolate_receptors<Vec3>(const CellCoupling&, std::span<Vec3>);

}  // namespace froude
