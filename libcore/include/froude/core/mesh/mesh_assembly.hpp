#pragma once
// Assembling a mesh from faces given in any order, the last step of a mesh-changing operation
// (refinement, layer insertion): each face with its owner, neighbour (-1 on the boundary), patch
// and the old face it came from. The faces are turned so the owner is the lower cell, ordered as
// OpenFOAM stores them (internal faces upper-triangular, then the boundary patch by patch, each
// patch in the order its faces were added), and the old mesh's zones follow the cells and faces.
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// The patch boundary face `f` of `mesh` is in (ContractError for an internal face).
label boundary_patch(const PolyMesh& mesh, label f);

class MeshAssembly {
public:
    /// Adds a face: its points in order (the area vector points out of `owner`), the cells on
    /// either side (neighbour -1 for a boundary face, which then goes to `patch`) and the old
    /// face it came from (-1 for a new one).
    void add_face(std::span<const label> points, label owner, label neighbour, label patch, label origin);
    std::size_t n_faces() const { return faces_.size(); }

    struct Result {
        PolyMesh mesh;
        std::vector<label> face_map;  ///< new face -> old face, -1 for new faces
    };
    /// The mesh of the added faces over `points`, with the patches of `old` (their names, types and
    /// extra entries). Its zones are `old`'s carried over: cell zones through `cell_map` (new cell
    /// -> old cell, -1 for none), face zones through the faces' origins (same flip), point zones as
    /// they are (old points keep their labels).
    Result assemble(const PolyMesh& old, std::vector<Vec3> points, std::span<const label> cell_map);

private:
    struct Face {
        label owner, neighbour, patch, origin, start, size;
    };
    std::vector<Face> faces_;
    std::vector<label> points_;
};

}  // namespace froude
