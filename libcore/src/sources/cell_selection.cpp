#include "froude/core/sources/cell_selection.hpp"

#include <algorithm>
#include <numeric>

#include "froude/core/io/writer.hpp"

namespace froude {

CellSelection::CellSelection(const Dict& dict, const PolyMesh& mesh, const Communicator& comm) {
    const std::string mode = dict.get_choice("selectionMode", {"all", "cellZone"});
    if (mode == "all") {
        cells_.resize(static_cast<std::size_t>(mesh.n_cells()));
        std::iota(cells_.begin(), cells_.end(), label{0});
        what_ = "all cells";
        measure(dict.at("selectionMode"), mesh, comm);
        return;
    }
    const Entry& zone_entry = dict.at("cellZone");
    const auto zone = zone_entry.get<std::string>();
    std::vector<std::string> names;
    for (const Zone& z : mesh.cell_zones()) {
        names.push_back(z.name);
        if (z.name == zone) cells_ = z.items;
    }
    // A zone may be empty on some processes of a parallel run, but it must exist in the mesh.
    if (comm.sum(static_cast<long long>(std::count(names.begin(), names.end(), zone))) == 0) {
        zone_entry.fail("no cellZone '" + zone + "' in constant/polyMesh/cellZones", "the name of a cell zone", names);
    }
    what_ = "cellZone '" + zone + "'";
    measure(zone_entry, mesh, comm);
}

CellSelection::CellSelection(std::vector<label> cells, std::string what, const Entry& where, const PolyMesh& mesh,
                             const Communicator& comm)
    : cells_(std::move(cells)), what_(std::move(what)) {
    measure(where, mesh, comm);
}

void CellSelection::measure(const Entry& where, const PolyMesh& mesh, const Communicator& comm) {
    const auto volumes = mesh.cell_volumes();
    scalar v = 0;
    for (const label c : cells_) v += volumes[static_cast<std::size_t>(c)];
    volume_ = comm.sum(v);
    size_ = comm.sum(static_cast<long long>(cells_.size()));
    if (size_ == 0) where.fail(what_ + " holds no cell of the mesh", "a selection inside the mesh");
}

std::string CellSelection::description() const {
    return what_ + ": " + std::to_string(size_) + " cells, " + format_scalar(volume_, 6) + " m^3";
}

}  // namespace froude
