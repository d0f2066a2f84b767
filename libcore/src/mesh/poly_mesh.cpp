#include "froude/core/mesh/poly_mesh.hpp"

#include <algorithm>
#include <string>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {
constexpr scalar vsmall = 1e-300;
constexpr scalar root_vsmall = 1e-150;
}  // namespace

bool Patch::is_coupled() const {
    return type == "processor" || type == "processorCyclic" || type == "cyclic" || type == "cyclicAMI" ||
           type == "overset";
}

PolyMesh::PolyMesh(std::vector<Vec3> points, std::vector<label> face_offsets, std::vector<label> face_points,
                   std::vector<label> owner, std::vector<label> neighbour, std::vector<Patch> patches)
    : points_(std::move(points)),
      face_offsets_(std::move(face_offsets)),
      face_points_(std::move(face_points)),
      owner_(std::move(owner)),
      neighbour_(std::move(neighbour)),
      patches_(std::move(patches)) {
    const label n_faces = static_cast<label>(owner_.size());
    FROUDE_REQUIRE(face_offsets_.size() == owner_.size() + 1,
                   "faces: " + std::to_string(face_offsets_.size() - 1) + ", owners: " + std::to_string(owner_.size()));
    FROUDE_REQUIRE(neighbour_.size() <= owner_.size(), "more neighbours than faces");
    if (face_offsets_.front() != 0 || face_offsets_.back() != static_cast<label>(face_points_.size()) ||
        !std::is_sorted(face_offsets_.begin(), face_offsets_.end())) {
        throw NumericalError("mesh: face offsets are not increasing from 0 to the number of face point labels");
    }
    for (std::size_t f = 0; f + 1 < face_offsets_.size(); ++f) {
        if (face_offsets_[f + 1] - face_offsets_[f] < 3) throw NumericalError("mesh: face " + std::to_string(f) + " has fewer than 3 points");
    }
    const label n_pts = static_cast<label>(points_.size());
    for (label p : face_points_) {
        if (p < 0 || p >= n_pts) {
            throw NumericalError("mesh: face refers to point " + std::to_string(p) + " but the mesh has " +
                                 std::to_string(n_pts) + " points");
        }
    }
    label max_cell = -1;
    for (label c : owner_) max_cell = std::max(max_cell, c);
    for (label c : neighbour_) max_cell = std::max(max_cell, c);
    for (label c : owner_)
        if (c < 0) throw NumericalError("mesh: negative owner cell label");
    for (label c : neighbour_)
        if (c < 0) throw NumericalError("mesh: negative neighbour cell label");
    // Every cell has at least four faces, so a label beyond the face count is corrupt data.
    if (max_cell >= n_faces) {
        throw NumericalError("mesh: cell label " + std::to_string(max_cell) + " but only " + std::to_string(n_faces) + " faces");
    }
    n_cells_ = max_cell + 1;
    label expected_start = static_cast<label>(neighbour_.size());
    for (const Patch& p : patches_) {
        if (p.start != expected_start || p.size < 0 || p.start + p.size > n_faces) {
            throw NumericalError("mesh: patch '" + p.name + "' has startFace " + std::to_string(p.start) +
                                 " nFaces " + std::to_string(p.size) + "; expected startFace " +
                                 std::to_string(expected_start));
        }
        expected_start += p.size;
    }
    if (expected_start != n_faces) {
        throw NumericalError("mesh: patches cover faces up to " + std::to_string(expected_start) + " of " +
                             std::to_string(n_faces));
    }
    compute_geometry();
}

label PolyMesh::find_patch(std::string_view name) const {
    for (std::size_t i = 0; i < patches_.size(); ++i)
        if (patches_[i].name == name) return static_cast<label>(i);
    return -1;
}

void PolyMesh::compute_geometry() {
    const std::size_t nf = owner_.size();
    face_centres_.assign(nf, Vec3{});
    face_areas_.assign(nf, Vec3{});
    mag_sf_.assign(nf, 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
        const auto pts = face(static_cast<label>(f));
        const std::size_t n = pts.size();
        if (n == 3) {
            const Vec3& a = points_[static_cast<std::size_t>(pts[0])];
            const Vec3& b = points_[static_cast<std::size_t>(pts[1])];
            const Vec3& c = points_[static_cast<std::size_t>(pts[2])];
            face_centres_[f] = (a + b + c) * (1.0 / 3.0);
            face_areas_[f] = 0.5 * cross(b - a, c - a);
        } else {
            // Triangles (p_i, p_i+1, estimated centre), weighted by their areas.
            Vec3 est{};
            for (label p : pts) est += points_[static_cast<std::size_t>(p)];
            est /= static_cast<scalar>(n);
            Vec3 sum_n{}, sum_ac{};
            scalar sum_a = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const Vec3& p0 = points_[static_cast<std::size_t>(pts[i])];
                const Vec3& p1 = points_[static_cast<std::size_t>(pts[(i + 1) % n])];
                const Vec3 c = p0 + p1 + est;
                const Vec3 nv = cross(p1 - p0, est - p0);
                const scalar a = mag(nv);
                sum_n += nv;
                sum_a += a;
                sum_ac += a * c;
            }
            if (sum_a < root_vsmall) {
                face_centres_[f] = est;
            } else {
                face_centres_[f] = (1.0 / 3.0) * sum_ac / sum_a;
                face_areas_[f] = 0.5 * sum_n;
            }
        }
        mag_sf_[f] = mag(face_areas_[f]);
    }

    const std::size_t nc = static_cast<std::size_t>(n_cells_);
    const std::size_t ni = neighbour_.size();
    // Estimated cell centre: average of the cell's face centres.
    std::vector<Vec3> est(nc, Vec3{});
    std::vector<label> n_cell_faces(nc, 0);
    for (std::size_t f = 0; f < nf; ++f) {
        est[static_cast<std::size_t>(owner_[f])] += face_centres_[f];
        ++n_cell_faces[static_cast<std::size_t>(owner_[f])];
    }
    for (std::size_t f = 0; f < ni; ++f) {
        est[static_cast<std::size_t>(neighbour_[f])] += face_centres_[f];
        ++n_cell_faces[static_cast<std::size_t>(neighbour_[f])];
    }
    for (std::size_t c = 0; c < nc; ++c) est[c] /= static_cast<scalar>(std::max<label>(1, n_cell_faces[c]));

    cell_centres_.assign(nc, Vec3{});
    cell_volumes_.assign(nc, 0.0);
    // Pyramids on each face with apex at the estimated centre: 3*volume and centroid.
    auto add_pyramid = [&](std::size_t c, std::size_t f, scalar sign) {
        const scalar pyr3 = sign * dot(face_areas_[f], face_centres_[f] - est[c]);
        const Vec3 pc = 0.75 * face_centres_[f] + 0.25 * est[c];
        cell_centres_[c] += pyr3 * pc;
        cell_volumes_[c] += pyr3;
    };
    for (std::size_t f = 0; f < nf; ++f) add_pyramid(static_cast<std::size_t>(owner_[f]), f, 1.0);
    for (std::size_t f = 0; f < ni; ++f) add_pyramid(static_cast<std::size_t>(neighbour_[f]), f, -1.0);
    for (std::size_t c = 0; c < nc; ++c) {
        if (std::abs(cell_volumes_[c]) > vsmall) {
            cell_centres_[c] /= cell_volumes_[c];
        } else {
            cell_centres_[c] = est[c];
        }
        cell_volumes_[c] *= 1.0 / 3.0;
    }

    weights_.assign(ni, 0.5);
    for (std::size_t f = 0; f < ni; ++f) {
        const scalar d_own = std::abs(dot(face_areas_[f], face_centres_[f] - cell_centres_[static_cast<std::size_t>(owner_[f])]));
        const scalar d_nei = std::abs(dot(face_areas_[f], cell_centres_[static_cast<std::size_t>(neighbour_[f])] - face_centres_[f]));
        const scalar sum = d_own + d_nei;
        weights_[f] = sum > vsmall ? d_nei / sum : 0.5;
    }
}

void PolyMesh::move_points(std::vector<Vec3> points) {
    FROUDE_REQUIRE(points.size() == points_.size(), "moved points: " + std::to_string(points.size()) + " for a mesh of " +
                                                        std::to_string(points_.size()));
    points_ = std::move(points);
    compute_geometry();
}

void PolyMesh::build_cell_faces() const {
    const std::size_t nc = static_cast<std::size_t>(n_cells_);
    cell_face_offsets_.assign(nc + 1, 0);
    for (label c : owner_) ++cell_face_offsets_[static_cast<std::size_t>(c) + 1];
    for (label c : neighbour_) ++cell_face_offsets_[static_cast<std::size_t>(c) + 1];
    for (std::size_t c = 0; c < nc; ++c) cell_face_offsets_[c + 1] += cell_face_offsets_[c];
    cell_face_labels_.resize(static_cast<std::size_t>(cell_face_offsets_[nc]));
    std::vector<label> fill(cell_face_offsets_.begin(), cell_face_offsets_.end() - 1);
    // Faces in increasing label order per cell, as OpenFOAM's cells() lists them.
    for (std::size_t f = 0; f < owner_.size(); ++f) {
        const auto c = static_cast<std::size_t>(owner_[f]);
        const auto nb = f < neighbour_.size() ? static_cast<std::size_t>(neighbour_[f]) : nc;
        cell_face_labels_[static_cast<std::size_t>(fill[c]++)] = static_cast<label>(f);
        if (nb < nc) cell_face_labels_[static_cast<std::size_t>(fill[nb]++)] = static_cast<label>(f);
    }
}

std::span<const label> PolyMesh::cell_face_offsets() const {
    if (cell_face_offsets_.empty()) build_cell_faces();
    return cell_face_offsets_;
}

std::span<const label> PolyMesh::cell_face_labels() const {
    if (cell_face_offsets_.empty()) build_cell_faces();
    return cell_face_labels_;
}

std::size_t PolyMesh::memory_bytes() const {
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    return bytes(points_) + bytes(face_offsets_) + bytes(face_points_) + bytes(owner_) + bytes(neighbour_) +
           bytes(face_centres_) + bytes(face_areas_) + bytes(cell_centres_) + bytes(mag_sf_) +
           bytes(cell_volumes_) + bytes(weights_) + bytes(cell_face_offsets_) + bytes(cell_face_labels_);
}

std::vector<std::pair<label, label>> mesh_edges(const PolyMesh& mesh) {
    std::vector<std::pair<label, label>> edges;
    edges.reserve(mesh.face_point_labels().size());
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const auto pts = mesh.face(f);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const label a = pts[i], b = pts[(i + 1) % pts.size()];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

}  // namespace froude
