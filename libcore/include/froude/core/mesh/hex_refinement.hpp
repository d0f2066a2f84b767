#pragma once
// Splitting hexahedral cells in two along one, two or three of their axes (OpenFOAM's refineMesh):
// each chosen cell is cut through the midpoints of its edges along the chosen axes, into 2, 4 or 8
// hexahedra. The cells beside it keep their shape but their faces gain the new points on shared
// edges, and a face shared with a split cell is split with it (those cells become polyhedra, as in
// OpenFOAM). A chosen cell must be a hexahedron: six faces, eight corners, possibly with points
// left on its edges by an earlier refinement of a neighbour (a cell whose side was split into
// several faces by a finer neighbour is not one, and is reported). Cells on coupled patches
// (processor, cyclic) are not split.
#include <array>
#include <functional>
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct HexRefinement {
    PolyMesh mesh;
    /// For each new cell, the cell it came from.
    std::vector<label> cell_map;
    /// For each new face, the face it came from, or -1 for a face inside a split cell.
    std::vector<label> face_map;
    /// The new cells made from split cells, in increasing order.
    std::vector<label> refined_cells;
};

/// Splits `cells` (increasing or not; duplicates ignored) across the cell axes best aligned with
/// each of `directions` (one to three non-parallel vectors, e.g. (1 0 0) and (0 1 0)). Original
/// points keep their labels; new points follow. Zones follow their cells and faces. Throws
/// InputError (naming the first offending cell and its centre) if a cell is not a hexahedron, if
/// two directions pick the same axis of a cell, or if a cell lies on a coupled patch.
HexRefinement refine_hex_cells(const PolyMesh& mesh, std::span<const label> cells, std::span<const Vec3> directions);

/// The directions to split a cell in (one to three), per cell: refineMesh's patchLocal system.
using CellDirections = std::function<std::vector<Vec3>(label cell)>;
/// The same with each cell's own directions.
HexRefinement refine_hex_cells(const PolyMesh& mesh, std::span<const label> cells, const CellDirections& directions);

/// Per cell, the unit outward normal of a face of `patch`, carried from the patch's faces through
/// the cells' faces (the first to arrive wins; zero where no face path leads): the `normal` of
/// refineMesh's patchLocal system, as OpenFOAM propagates it from the patch.
std::vector<Vec3> patch_normals_of_cells(const PolyMesh& mesh, label patch);

}  // namespace froude
