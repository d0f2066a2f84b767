#pragma once
// A triangulated surface (OpenFOAM's triSurface, constant/triSurface/*.stl): points and
// triangles, with coincident STL vertices merged so that neighbouring triangles share points.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

struct TriSurface {
    std::vector<Vec3> points;
    std::vector<std::array<label, 3>> triangles;
};

/// Reads an STL file, ASCII or binary (told apart by content); an InputError names the file and,
/// for ASCII, the line of anything malformed. Vertices with identical coordinates become one point.
TriSurface read_stl(const std::filesystem::path& file);

}  // namespace froude
