#pragma once
// Surfaces a mesher searches, as OpenFOAM's searchableSurfaces of snappyHexMeshDict's `geometry`:
//   DTC-scaled.stl { type triSurfaceMesh; name hull; regions { patch0 { name hullWall; } } }
//   box1           { type searchableBox; min (0 0 0); max (1 1 1); }
//   ball           { type searchableSphere; centre (0 0 0); radius 1; }
//   shaft          { type searchableCylinder; point1 (0 0 0); point2 (1 0 0); radius 0.1; }
// A triSurfaceMesh is a file of constant/triSurface (STL or OBJ, maybe gzipped) named by the key;
// its name is `name` or the file name without extensions, its regions the file's (renamed by
// `regions`). The analytic shapes have one region, region0. Queries: the first (and every)
// intersection with a segment, the nearest point, and inside/outside for closed surfaces.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/surface_side.hpp"

namespace froude {

struct SurfaceHit {
    Vec3 point;
    label region = 0;
    Vec3 normal;   ///< unit, pointing out of the enclosed side (closed surfaces)
    scalar t = 0;  ///< along a segment a -> b: point = a + t (b - a); for nearest: the distance
};

class SearchableSurface {
public:
    virtual ~SearchableSurface() = default;
    const std::string& name() const { return name_; }
    /// Region names (a patch each when the surface is meshed).
    const std::vector<std::string>& regions() const { return regions_; }
    virtual std::string type() const = 0;

    virtual std::vector<SurfaceHit> all_hits(const Vec3& a, const Vec3& b) const = 0;
    std::optional<SurfaceHit> first_hit(const Vec3& a, const Vec3& b) const;
    virtual SurfaceHit nearest(const Vec3& x) const = 0;
    /// Inside, outside or on; InputError naming the surface if it is not closed.
    virtual Side side(const Vec3& x) const = 0;
    /// Bounding box (min, max).
    virtual std::pair<Vec3, Vec3> bounds() const = 0;

protected:
    std::string name_;
    std::vector<std::string> regions_;
};

/// The surface of `geometry`'s entry `key` (its dictionary `d`); STL/OBJ files under `tri_surface_dir`.
std::unique_ptr<SearchableSurface> make_searchable_surface(const std::string& key, const Dict& d, const std::filesystem::path& tri_surface_dir);

}  // namespace froude
