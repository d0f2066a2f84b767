#pragma once
// Reading and writing constant/polyMesh in OpenFOAM's format: points, faces (faceList or
// faceCompactList), owner, neighbour, boundary, and the cellZones/faceZones/pointZones files;
// ASCII or binary, each optionally gzip-compressed.
#include <filesystem>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct MeshWriteOptions {
    bool binary = false;
    int precision = 6;
    bool compress = false;
};

/// Reads `dir` (a polyMesh directory). InputError naming the file on malformed data.
PolyMesh read_poly_mesh(const std::filesystem::path& dir);
/// Writes the mesh into `dir` (created), each file atomically.
void write_poly_mesh(const PolyMesh& mesh, const std::filesystem::path& dir, const MeshWriteOptions& opts = {});

}  // namespace froude
