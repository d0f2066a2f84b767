#pragma once
// Where and how the mesh tools write a mesh: the format of system/controlDict if the case has one
// (writeFormat, writePrecision raised to at least 10 digits as OpenFOAM's mesh tools write points:
// fewer would move a 2-D mesh's two planes apart, writeCompression), into constant/polyMesh or,
// for a tool changing a mesh without -overwrite, into the next time's polyMesh (start time plus
// deltaT, as OpenFOAM's refineMesh and snappyHexMesh do).
#include <filesystem>
#include <string>

#include "froude/core/io/case.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"

namespace froude {

struct MeshOutput {
    MeshWriteOptions options;
    std::filesystem::path dir;  ///< the polyMesh directory to write
};

/// `next_time`: write to the next time directory (needs the controlDict; InputError naming `tool`
/// otherwise). The controlDict's keys are marked read: the mesh tools use only these.
MeshOutput mesh_output(Case& run, bool next_time, const std::string& tool);

}  // namespace froude
