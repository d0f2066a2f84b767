#pragma once
// outletInlet: fixed value `outletValue` where the flux leaves (phi > 0), zero gradient where it
// enters; the mirror of inletOutlet (OpenFOAM's mixed condition with valueFraction = pos0(phi)).
#include "froude/core/bc/inlet_outlet.hpp"

namespace froude {

template <class T>
class OutletInlet : public InletOutlet<T> {
public:
    OutletInlet(const PolyMesh& mesh, label patch, const Dict& params, std::span<const T> cells)
        : InletOutlet<T>(mesh, patch, params, cells, "outletValue", true) {}
};

}  // namespace froude
