#pragma once
// Import of gmsh meshes (MSH 2.2 and 4.1, ASCII) as OpenFOAM's gmshToFoam does it: tetrahedra,
// hexahedra, prisms and pyramids become cells; triangles and quadrilaterals on the boundary name
// the patches by their physical group ("patch<tag>" without a name), the remaining boundary faces
// go to the patch defaultFaces; 3-D physical groups become cell zones. Faces point out of their
// owner whichever way gmsh ordered the nodes.
#include <filesystem>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// Reads `file`; InputError naming the file and line of anything malformed or unsupported.
PolyMesh read_gmsh(const std::filesystem::path& file);

}  // namespace froude
