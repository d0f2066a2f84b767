#pragma once
// Polyhedral, face-addressed mesh as OpenFOAM's polyMesh: points; faces (point lists, stored
// compactly as offsets + labels); owner per face; neighbour per internal face; internal faces
// first (upper-triangular order), then boundary faces patch by patch; zones. Geometry is computed
// as OpenFOAM computes it: face centres and area vectors by triangle decomposition about the
// face's point average, cell centres and volumes by pyramid decomposition about the average of
// the cell's face centres.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

struct Patch {
    std::string name;
    std::string type;                     ///< patch, wall, empty, symmetryPlane, processor, ...
    label start = 0;                      ///< first face
    label size = 0;                       ///< number of faces
    std::vector<std::string> in_groups;   ///< inGroups, e.g. (wall)
    /// Other entries of the boundary file (neighbourPatch, transform, ...) as written, in order.
    std::vector<std::pair<std::string, std::string>> extra;
    bool is_coupled() const;              ///< processor, cyclic, overset-type patches
};

struct Zone {
    std::string name;
    std::vector<label> items;      ///< cells, faces or points
    std::vector<char> flip_map;    ///< face zones only
};

class PolyMesh {
public:
    PolyMesh() = default;
    /// Takes the topology; the geometry is computed at once. Throws InputError on invalid
    /// addressing (labels out of range, owner > neighbour is allowed but counted by checks).
    PolyMesh(std::vector<Vec3> points, std::vector<label> face_offsets, std::vector<label> face_points,
             std::vector<label> owner, std::vector<label> neighbour, std::vector<Patch> patches);
    PolyMesh(PolyMesh&&) noexcept = default;
    PolyMesh& operator=(PolyMesh&&) noexcept = default;
    PolyMesh(const PolyMesh&) = delete;
    PolyMesh& operator=(const PolyMesh&) = delete;

    label n_points() const { return static_cast<label>(points_.size()); }
    label n_faces() const { return static_cast<label>(owner_.size()); }
    label n_internal_faces() const { return static_cast<label>(neighbour_.size()); }
    label n_cells() const { return n_cells_; }

    std::span<const Vec3> points() const { return points_; }
    std::span<const label> face(label f) const {
        return {face_points_.data() + face_offsets_[static_cast<std::size_t>(f)],
                static_cast<std::size_t>(face_offsets_[static_cast<std::size_t>(f) + 1] -
                                         face_offsets_[static_cast<std::size_t>(f)])};
    }
    std::span<const label> face_offsets() const { return face_offsets_; }
    std::span<const label> face_point_labels() const { return face_points_; }
    std::span<const label> owner() const { return owner_; }
    std::span<const label> neighbour() const { return neighbour_; }
    const std::vector<Patch>& patches() const { return patches_; }
    std::vector<Patch>& patches() { return patches_; }
    /// Index of the named patch, or -1.
    label find_patch(std::string_view name) const;

    std::vector<Zone>& cell_zones() { return cell_zones_; }
    std::vector<Zone>& face_zones() { return face_zones_; }
    std::vector<Zone>& point_zones() { return point_zones_; }
    const std::vector<Zone>& cell_zones() const { return cell_zones_; }
    const std::vector<Zone>& face_zones() const { return face_zones_; }
    const std::vector<Zone>& point_zones() const { return point_zones_; }

    // ---- geometry ----
    std::span<const Vec3> face_centres() const { return face_centres_; }
    std::span<const Vec3> face_areas() const { return face_areas_; }     ///< area vectors Sf
    std::span<const scalar> face_mag_areas() const { return mag_sf_; }  ///< |Sf|
    std::span<const Vec3> cell_centres() const { return cell_centres_; }
    std::span<const scalar> cell_volumes() const { return cell_volumes_; }
    /// Linear interpolation weights of internal faces (owner side), OpenFOAM's definition.
    std::span<const scalar> weights() const { return weights_; }

    /// Faces of each cell (CSR), built on first use.
    std::span<const label> cell_face_offsets() const;
    std::span<const label> cell_face_labels() const;

    void compute_geometry();
    /// New positions of the points (same number, same topology); the geometry is recomputed.
    void move_points(std::vector<Vec3> points);
    /// Bytes held by topology and geometry (for the memory benchmark).
    std::size_t memory_bytes() const;

private:
    void build_cell_faces() const;
    std::vector<Vec3> points_;
    std::vector<label> face_offsets_;
    std::vector<label> face_points_;
    std::vector<label> owner_;
    std::vector<label> neighbour_;
    std::vector<Patch> patches_;
    std::vector<Zone> cell_zones_, face_zones_, point_zones_;
    label n_cells_ = 0;

    std::vector<Vec3> face_centres_, face_areas_, cell_centres_;
    std::vector<scalar> mag_sf_, cell_volumes_, weights_;
    mutable std::vector<label> cell_face_offsets_, cell_face_labels_;
};

/// One key per edge whichever way round its points are given (for hash maps over edges).
inline std::uint64_t edge_key(label a, label b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

/// The mesh's edges: each pair of points consecutive in some face, (lower, higher) label, sorted.
std::vector<std::pair<label, label>> mesh_edges(const PolyMesh& mesh);

}  // namespace froude
