#pragma once
// The cells a source acts on, with OpenFOAM v1912's keys: selectionMode all; or selectionMode cellZone;
// cellZone <name>; (a zone of constant/polyMesh/cellZones). A selection that holds no cell on any process
// is an error at its key: a source that acts nowhere is a mistake in the case. Geometric zones (a sponge
// layer's slab) hand their cells in directly.
#include <span>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

class CellSelection {
public:
    /// Reads selectionMode (and cellZone) from `dict`.
    CellSelection(const Dict& dict, const PolyMesh& mesh, const Communicator& comm);
    /// The given cells (`what` says how they were chosen, for the log); `where` is the entry an
    /// empty selection is reported at.
    CellSelection(std::vector<label> cells, std::string what, const Entry& where, const PolyMesh& mesh,
                  const Communicator& comm);

    std::span<const label> cells() const { return cells_; }
    /// Total volume of the selected cells over all processes.
    scalar volume() const { return volume_; }
    /// Number of selected cells over all processes.
    long long size() const { return size_; }
    /// "cellZone 'disk': 1200 cells, 0.0031 m^3".
    std::string description() const;

private:
    void measure(const Entry& where, const PolyMesh& mesh, const Communicator& comm);
    std::vector<label> cells_;
    std::string what_;
    scalar volume_ = 0;
    long long size_ = 0;
};

}  // namespace froude
