#include "froude/overset/component_grids.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "froude/core/util/error.hpp"

namespace froude::overset {

ComponentGrids::ComponentGrids(const PolyMesh& mesh, std::span<const scalar> zone_of_cell, const std::string& source)
    : mesh_(mesh) {
    const auto nc = static_cast<std::size_t>(mesh.n_cells());
    if (zone_of_cell.size() != nc) {
        throw_file_error(source, std::to_string(zone_of_cell.size()) + " zoneID values for a mesh of " + std::to_string(nc) + " cells");
    }
    zone_.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
        const scalar z = zone_of_cell[c];
        if (!(z >= 0) || std::abs(z - std::round(z)) > 1e-6 || z > 1000) {
            throw_file_error(source, "zoneID of cell " + std::to_string(c) + " is " + std::to_string(z),
                             "give each cell the whole number 0, 1, 2, ... of its component grid (setFields)");
        }
        zone_[c] = static_cast<label>(std::lround(z));
        const auto zi = static_cast<std::size_t>(zone_[c]);
        if (cells_.size() <= zi) cells_.resize(zi + 1);
        cells_[zi].push_back(static_cast<label>(c));
    }
    for (std::size_t z = 0; z < cells_.size(); ++z) {
        if (cells_[z].empty()) throw_file_error(source, "no cell has zoneID " + std::to_string(z), "number the component grids 0, 1, 2, ... without gaps");
    }
    wall_faces_.resize(cells_.size());

    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    std::vector<label> count(nc, 0);
    for (std::size_t f = 0; f < nei.size(); ++f) {
        const auto o = static_cast<std::size_t>(own[f]), n = static_cast<std::size_t>(nei[f]);
        if (zone_[o] != zone_[n]) {
            throw_file_error(source, "internal face " + std::to_string(f) + " joins cell " + std::to_string(o) + " (zone " +
                                         std::to_string(zone_[o]) + ") and cell " + std::to_string(n) + " (zone " + std::to_string(zone_[n]) + ")",
                             "the component grids of an overset mesh are disjoint meshes (merged with mergeMeshes): give all cells of one grid its zoneID");
        }
        ++count[o];
        ++count[n];
    }
    nbr_offsets_.assign(nc + 1, 0);
    for (std::size_t c = 0; c < nc; ++c) nbr_offsets_[c + 1] = nbr_offsets_[c] + count[c];
    nbr_.resize(static_cast<std::size_t>(nbr_offsets_[nc]));
    std::vector<label> fill(nbr_offsets_.begin(), nbr_offsets_.end() - 1);
    for (std::size_t f = 0; f < nei.size(); ++f) {
        nbr_[static_cast<std::size_t>(fill[static_cast<std::size_t>(own[f])]++)] = nei[f];
        nbr_[static_cast<std::size_t>(fill[static_cast<std::size_t>(nei[f])]++)] = own[f];
    }

    layer_.assign(nc, far_from_boundary);
    overset_faces_.resize(cells_.size());
    std::deque<label> front;
    Vec3 empty_normal{};
    for (const Patch& p : mesh.patches()) {
        for (label f = p.start; f < p.start + p.size; ++f) {
            const label c = own[static_cast<std::size_t>(f)];
            const auto z = static_cast<std::size_t>(zone_[static_cast<std::size_t>(c)]);
            if (p.type == "empty") {
                two_d_ = true;
                const Vec3 a = mesh.face_areas()[static_cast<std::size_t>(f)];
                empty_normal += dot(a, empty_normal) < 0 ? -1.0 * a : a;
            }
            if (p.type == "wall") wall_faces_[z].push_back(f);
            if (p.type == "overset") overset_faces_[z].push_back(f);
            if (p.type == "overset" && layer_[static_cast<std::size_t>(c)] != 1) {
                layer_[static_cast<std::size_t>(c)] = 1;
                front.push_back(c);
            }
        }
    }
    if (two_d_ && mag(empty_normal) > 0) {  // the depth: the mesh's extent along the empty patches' normal
        const Vec3 n = empty_normal / mag(empty_normal);
        scalar lo = 1e300, hi = -1e300;
        for (const Vec3& x : mesh.points()) {
            lo = std::min(lo, dot(x, n));
            hi = std::max(hi, dot(x, n));
        }
        depth_ = hi - lo;
    }
    boundary_size_.assign(cells_.size(), 0.0);
    std::vector<label> n_boundary(cells_.size(), 0);
    for (std::size_t c = 0; c < nc; ++c) {
        if (layer_[c] != 1) continue;
        boundary_size_[static_cast<std::size_t>(zone_[c])] += cell_size(static_cast<label>(c));
        ++n_boundary[static_cast<std::size_t>(zone_[c])];
    }
    for (std::size_t z = 0; z < cells_.size(); ++z)
        if (n_boundary[z] > 0) boundary_size_[z] /= static_cast<scalar>(n_boundary[z]);
    while (!front.empty()) {  // breadth first: layers count cells from the overset boundary
        const label c = front.front();
        front.pop_front();
        for (const label n : neighbours(c)) {
            if (layer_[static_cast<std::size_t>(n)] != far_from_boundary) continue;
            layer_[static_cast<std::size_t>(n)] = layer_[static_cast<std::size_t>(c)] + 1;
            front.push_back(n);
        }
    }
}

scalar ComponentGrids::cell_size(label cell) const {
    const scalar v = mesh_.cell_volumes()[static_cast<std::size_t>(cell)];
    return two_d_ ? std::sqrt(v / depth_) : std::cbrt(v);
}

}  // namespace froude::overset
