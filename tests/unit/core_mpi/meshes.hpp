#pragma once
// The meshes of the MPI tests: every rank builds the same one, then keeps its part.
#include <string>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"

namespace froude::test {

/// nx x ny x 1 cells on a 3 x 2 box (2-D: front and back empty), walls around.
inline PolyMesh mpi_box(int nx, int ny) {
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (3 0 0) (3 2 0) (0 2 0) (0 0 0.1) (3 0 0.1) (3 2 0.1) (0 2 0.1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + std::to_string(nx) + " " + std::to_string(ny) + R"( 1) simpleGrading (1 1 1) );
boundary (
    walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
)", "blockMeshDict"));
}

}  // namespace froude::test
