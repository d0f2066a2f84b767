#pragma once
// Reading and writing constant/polyMesh in OpenFOAM's format: points, faces (faceList or
// faceCompactList), owner, neighbour, boundary, and the cellZones/faceZones/pointZones files;
// ASCII or binary, each optionally gzip-compressed.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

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
/// Writes the points file alone (a moving mesh's <time>/polyMesh/points), atomically.
void write_points_file(const PolyMesh& mesh, const std::filesystem::path& file, const MeshWriteOptions& opts = {});

/// Writes the cellZones, faceZones and pointZones files of `dir` (a file whose zones list is empty
/// is removed), each atomically.
void write_zone_files(const PolyMesh& mesh, const std::filesystem::path& dir, const MeshWriteOptions& opts = {});

/// A set of constant/polyMesh/sets (cellSet, faceSet, pointSet: a label list), sorted, duplicates dropped.
std::vector<label> read_set_file(const std::filesystem::path& file);
/// Writes one (ASCII, atomically) with its FoamFile class (cellSet, faceSet, pointSet).
void write_set_file(const std::filesystem::path& file, const std::string& class_name, std::span<const label> items);

/// A labelList file of constant/polyMesh (owner, cellProcAddressing, ...).
std::vector<label> read_label_list_file(const std::filesystem::path& file);
/// Writes one (ASCII, atomically), its object named after the file.
void write_label_list_file(const std::filesystem::path& file, std::span<const label> values);

}  // namespace froude
