#pragma once
// Field files split over processors and put back together, at the level of the file's entries
// (any boundary condition, known to Froude or not, carries over): internalField by the cell
// addressing; in each patch entry, every `nonuniform List` of the patch's size by the face
// addressing, every other entry verbatim; processor patches get `type processor;` and the face
// values interpolated linearly between the two cells (uniform when the internal field is).
// Values are written in the shortest form that reads back as the same number: the round trip is exact.
// Fields: volScalarField, volVectorField and surfaceScalarField (phi: internalField on the internal
// faces, its sign turned on faces a processor sees flipped; processor patches hold whole-mesh
// internal faces).
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/parallel/decomposition.hpp"

namespace froude {

/// True for the field classes the functions below handle.
bool decomposable_field_class(const std::string& field_class);

/// Processor `sub`'s file of the field `file` (parsed; class `field_class`) of the whole mesh.
std::string decompose_field_file(const Dict& file, const std::string& field_class, const std::string& name,
                                 const std::string& time_name, const PolyMesh& whole, const SubMesh& sub);

/// The whole mesh's file from the processors' files (parsed, in processor order) and sub-meshes.
std::string reconstruct_field_file(const std::vector<const Dict*>& files, const std::string& field_class, const std::string& name,
                                   const std::string& time_name, const PolyMesh& whole, const std::vector<SubMesh>& subs);

}  // namespace froude
