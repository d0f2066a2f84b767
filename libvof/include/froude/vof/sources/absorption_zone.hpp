#pragma once
// The slab a sponge layer or a relaxation zone occupies: from the plane through `origin` normal to `direction`
// (the zone's inner edge, where the computed solution is left alone) over `length` towards the boundary,
//     xi = (x - origin) . direction / length,   the zone is 0 < xi <= 1
// (cell centres). direction (1 0 0) puts the zone at the downstream end of a tank along +x, (-1 0 0) at its
// upstream end, (0 +-1 0) at the sides. A slab that holds no cell is an error at `origin`.
#include <vector>

#include "froude/core/sources/cell_selection.hpp"

namespace froude::vof {

class AbsorptionZone {
public:
    /// Reads origin, direction (any non-zero length: normalised) and length (> 0).
    AbsorptionZone(const Dict& dict, const PolyMesh& mesh, const Communicator& comm);

    const CellSelection& selection() const { return cells_; }
    std::span<const label> cells() const { return cells_.cells(); }
    /// xi of each selected cell, in the order of cells().
    const std::vector<scalar>& xi() const { return xi_; }
    scalar length() const { return length_; }

private:
    static CellSelection select(const Dict& dict, const PolyMesh& mesh, const Communicator& comm, std::vector<scalar>& xi);
    std::vector<scalar> xi_;
    scalar length_ = 0;
    CellSelection cells_;
};

}  // namespace froude::vof
