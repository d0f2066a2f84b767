#pragma once
// Domain decomposition as OpenFOAM's decomposePar does it: a processor for every cell from
// system/decomposeParDict, then the processor sub-meshes with their processor patches and the
// addressing back to the whole mesh.
//
// Methods (decomposeParDict `method`, coefficients in `<method>Coeffs` or `coeffs`):
//   simple        n (nx ny nz), delta: the cell centres, turned by a small rotation `delta` (rad;
//                 default 0.001) so that ties on regular meshes break, are sorted by x and cut
//                 into nx groups of equal count, sorted again by y into ny groups and by z into nz,
//                 independently; processor = ix + nx (iy + ny iz)
//   hierarchical  n, delta, order (default xyz): cut along the first direction of `order`, each
//                 group along the second, each part along the third
//   scotch, metis the cell graph partitioned by libscotch / METIS (graph_partition.hpp); their
//                 coefficients are optional
// (manual, a cell-to-processor file, is not available yet.)
//
// Sub-mesh layout (OpenFOAM's): cells in the whole mesh's order; internal faces in the whole
// mesh's order; then every patch of the whole mesh (possibly with no faces); then one processor
// patch per neighbouring processor, in increasing processor order, named procBoundary<me>to<it>,
// its faces in the whole mesh's face order (the same order on both sides). A face whose whole-mesh
// owner is on the other processor is flipped (first point kept, the rest reversed). Points: those
// the sub-mesh uses, in the whole mesh's order. Cell, face and point zones keep the members on the
// processor, in increasing local order (a face zone member reversed here has its flip toggled).
// Addressing (OpenFOAM's files): pointProcAddressing, faceProcAddressing (whole-mesh face + 1,
// negated for a flipped face), cellProcAddressing, boundaryProcAddressing (whole-mesh patch, -1
// for processor patches).
#include <filesystem>
#include <span>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// The processor of every cell. InputError (naming the file, line and key) on an unknown method or
/// a product of n that is not numberOfSubdomains.
std::vector<label> decompose(const PolyMesh& mesh, const Dict& decompose_par_dict);

struct SubMesh {
    PolyMesh mesh;
    std::vector<label> point_addressing;     ///< whole-mesh point of each point
    std::vector<label> face_addressing;      ///< +-(whole-mesh face + 1), negative when flipped
    std::vector<label> cell_addressing;      ///< whole-mesh cell of each cell
    std::vector<label> boundary_addressing;  ///< whole-mesh patch of each patch, -1 for processor patches
};

/// The sub-mesh of every processor 0 ... n_processors - 1 (a processor without cells is an error).
std::vector<SubMesh> split_mesh(const PolyMesh& mesh, std::span<const label> cell_processor, label n_processors);

/// Writes the sub-mesh into a polyMesh directory (the mesh files and the four addressing files),
/// points with 17 digits so that the processor mesh is the serial mesh bit for bit.
void write_sub_mesh(const SubMesh& sub, const std::filesystem::path& dir);
/// Reads one back (InputError naming a missing or inconsistent addressing file).
SubMesh read_sub_mesh(const std::filesystem::path& dir);

/// The processor patch name OpenFOAM uses: procBoundary<me>to<neighbour>.
std::string processor_patch_name(label me, label neighbour);

}  // namespace froude
