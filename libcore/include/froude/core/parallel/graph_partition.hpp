#pragma once
// Graph partitioning of a mesh's cells (the cell graph: cells joined by internal faces) with the
// Debian libraries OpenFOAM's decomposePar uses, behind one interface:
//   scotch   SCOTCH_graphMap onto a complete graph of n parts (processorWeights: a weighted one),
//            with an optional mapping `strategy` string; repeatable (a deterministic context with a
//            fixed seed: Debian's scotch maps with threads)
//   metis    METIS_PartGraphKway (`method k-way`, the default) or METIS_PartGraphRecursive
//            (`method recursive`), processorWeights as target part fractions
// Neither library's result equals OpenFOAM's bit for bit (different versions and defaults): what
// is guaranteed is a balanced partition with a small cut, every processor holding cells.
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// The processor of each cell by scotch; `coeffs` (scotchCoeffs, may be null) holds
/// processorWeights and strategy. InputError naming the key for bad coefficients.
std::vector<label> scotch_partition(const PolyMesh& mesh, label n_parts, const Dict* coeffs);

/// The processor of each cell by METIS; `coeffs` (metisCoeffs, may be null) holds method and
/// processorWeights.
std::vector<label> metis_partition(const PolyMesh& mesh, label n_parts, const Dict* coeffs);

}  // namespace froude
