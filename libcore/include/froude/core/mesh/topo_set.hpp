#pragma once
// OpenFOAM's topoSet: named sets of a mesh (constant/polyMesh/sets/<name>: cellSet, faceSet) and
// cell zones, changed by the actions of a topoSetDict:
//   actions
//   (
//       { name c0; type cellSet; action new; source boxToCell; box (0 0 0) (1 1 1); }
//       { name c0; type cellSet; action add; source sphereToCell; sourceInfo { centre (0 0 0); radius 1; } }
//       { name z0; type cellZoneSet; action new; source setToCellZone; set c0; }
//   );
// type: cellSet, faceSet, cellZoneSet. action: new, add, subtract (or delete), subset, invert,
// clear, remove. A source's keys sit in `sourceInfo { }` or, as OpenFOAM v1912 also allows, in the
// action itself. Cell sources: those of cell_sources.hpp (boxToCell, cylinderToCell, sphereToCell,
// surfaceToCell, regionToCell, zoneToCell) and cellToCell (set or sets), faceToCell (set; option
// owner, neighbour, any, all), nbrToCell (neighbours N: cells with at most N neighbouring cells);
// setToCellZone (set) for zones. Face sources: boxToFace (box/boxes: face centres), patchToFace
// (patch name or regular expression), cellToFace (set; option all: every face of the cells, both:
// faces with both cells in the set), faceToFace (set), zoneToFace (zone).
// Nothing is written until every action has run: a bad action leaves the files as they were.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

class TopoSets {
public:
    /// Sets live in `polymesh_dir`/sets; cell zones are `mesh`'s (changed in place).
    TopoSets(PolyMesh& mesh, std::filesystem::path polymesh_dir);

    /// Runs the `actions` list of a topoSetDict, printing OpenFOAM-like lines to `log`.
    void run(const Dict& topo_set_dict, std::ostream& log);
    /// Writes the sets and the zone files that changed (a removed set's file is deleted).
    void write() const;

    /// A cell or face set's members (sorted), read from its file on first use; InputError at
    /// `where` if there is no such set.
    const std::vector<label>& cell_set(const std::string& name, const Entry& where) { return get(cells_, name, "cellSet", where); }
    const std::vector<label>& face_set(const std::string& name, const Entry& where) { return get(faces_, name, "faceSet", where); }

private:
    struct Set {
        std::vector<label> items;
        bool changed = false, removed = false;
    };
    using Sets = std::map<std::string, Set>;
    std::vector<label>& get(Sets& sets, const std::string& name, const char* type, const Entry& where);
    void run_action(const Dict& action, std::ostream& log);
    std::vector<label> select_cells(const std::string& source, const Entry& where, const Dict& info);
    std::vector<label> select_faces(const std::string& source, const Entry& where, const Dict& info);

    PolyMesh& mesh_;
    std::filesystem::path dir_;
    Sets cells_, faces_;
    bool zones_changed_ = false;
};

}  // namespace froude
