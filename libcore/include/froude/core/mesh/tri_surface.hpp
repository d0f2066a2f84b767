#pragma once
// A triangulated surface (OpenFOAM's triSurface, constant/triSurface/*.stl, *.obj): points,
// triangles and their regions (an ASCII STL file's solids, an OBJ file's groups), with coincident
// STL vertices merged so that neighbouring triangles share points.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

struct TriSurface {
    std::vector<Vec3> points;
    std::vector<std::array<label, 3>> triangles;
    std::vector<label> regions;             ///< per triangle, an index into region_names
    std::vector<std::string> region_names;  ///< at least one ("patch0" when the file names none)
};

/// Reads an STL file, ASCII or binary (told apart by content), gzip-compressed or not (`file` may
/// omit the .gz); an InputError names the file and, for ASCII, the line of anything malformed.
/// Vertices with identical coordinates become one point; each ASCII `solid name` is a region.
TriSurface read_stl(const std::filesystem::path& file);
/// Reads a Wavefront OBJ file (`v x y z`, `f i j k ...` with 1-based or negative indices, polygons
/// split into triangle fans from their first vertex (right for convex polygons), `g`/`o` names
/// starting regions), gzip-compressed or not.
TriSurface read_obj(const std::filesystem::path& file);
/// STL or OBJ by the file's extension (.stl, .stlb, .obj, each possibly with .gz).
TriSurface read_tri_surface(const std::filesystem::path& file);
/// Writes `s` by the file's extension: ASCII STL with a solid per region (.stl), or OBJ with a
/// group per region (.obj); gzip-compressed if the name ends in .gz. Atomically.
void write_tri_surface(const TriSurface& s, const std::filesystem::path& file);

}  // namespace froude
