#pragma once
// noSlip: the velocity is zero on the wall (a fixedValue of zero, for vectors only).
#include "froude/core/bc/fixed_value.hpp"

namespace froude {

class NoSlip : public FixedValue<Vec3> {
public:
    NoSlip(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells);
};

}  // namespace froude
