#include "froude/core/bc/no_slip.hpp"

namespace froude {

NoSlip::NoSlip(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells)
    : FixedValue<Vec3>(mesh, patch, params, cells) {
    std::fill(values_.begin(), values_.end(), Vec3{});
}

}  // namespace froude
