#include "froude/overset/cell_locator.hpp"

#include <algorithm>
#include <cmath>

namespace froude::overset {

namespace {

struct Box {
    Vec3 lo, hi;
};

Box cell_box(const PolyMesh& mesh, label c) {
    const auto off = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    const auto pts = mesh.points();
    Box b{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
    for (auto k = off[static_cast<std::size_t>(c)]; k < off[static_cast<std::size_t>(c) + 1]; ++k) {
        for (const label p : mesh.face(faces[static_cast<std::size_t>(k)])) {
            for (int d = 0; d < 3; ++d) {
                b.lo[d] = std::min(b.lo[d], pts[static_cast<std::size_t>(p)][d]);
                b.hi[d] = std::max(b.hi[d], pts[static_cast<std::size_t>(p)][d]);
            }
        }
    }
    return b;
}

}  // namespace

CellLocator::CellLocator(const PolyMesh& mesh, std::span<const label> cells) : mesh_(mesh) {
    cell_size_.assign(static_cast<std::size_t>(mesh.n_cells()), 0.0);
    std::vector<Box> boxes;
    boxes.reserve(cells.size());
    lo_ = {1e300, 1e300, 1e300};
    hi_ = {-1e300, -1e300, -1e300};
    for (const label c : cells) {
        Box b = cell_box(mesh, c);
        const scalar h = std::cbrt(mesh.cell_volumes()[static_cast<std::size_t>(c)]);
        cell_size_[static_cast<std::size_t>(c)] = h;
        for (int d = 0; d < 3; ++d) {  // a little margin: points on the cell's faces find it
            b.lo[d] -= 1e-9 * h;
            b.hi[d] += 1e-9 * h;
            lo_[d] = std::min(lo_[d], b.lo[d]);
            hi_[d] = std::max(hi_[d], b.hi[d]);
        }
        boxes.push_back(b);
    }
    if (cells.empty()) return;
    // About one cell per bin, bins as near cubic as the box allows (flat directions get one).
    const Vec3 ext = hi_ - lo_;
    const scalar vol_scale = std::max({ext[0], ext[1], ext[2]});
    int active = 0;
    scalar prod = 1;
    for (int d = 0; d < 3; ++d) {
        if (ext[d] > 1e-6 * vol_scale) {
            ++active;
            prod *= ext[d];
        }
    }
    const scalar side = std::pow(prod / static_cast<scalar>(cells.size()), 1.0 / std::max(active, 1));
    for (int d = 0; d < 3; ++d) {
        n_[static_cast<std::size_t>(d)] = ext[d] > 1e-6 * vol_scale ? std::clamp<label>(static_cast<label>(ext[d] / side), 1, 1 << 20) : 1;
        inv_size_[d] = ext[d] > 0 ? static_cast<scalar>(n_[static_cast<std::size_t>(d)]) / ext[d] : 0.0;
    }
    const std::size_t n_bins = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]);
    std::vector<label> count(n_bins + 1, 0);
    auto for_bins = [&](const Box& b, auto&& fn) {
        const auto a = bin_of(b.lo), z = bin_of(b.hi);
        for (label k = a[2]; k <= z[2]; ++k)
            for (label j = a[1]; j <= z[1]; ++j)
                for (label i = a[0]; i <= z[0]; ++i) fn(bin_index({i, j, k}));
    };
    for (const Box& b : boxes) for_bins(b, [&](std::size_t bin) { ++count[bin + 1]; });
    for (std::size_t i = 0; i < n_bins; ++i) count[i + 1] += count[i];
    bin_offsets_ = count;
    bin_cells_.resize(static_cast<std::size_t>(count[n_bins]));
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        for_bins(boxes[k], [&](std::size_t bin) { bin_cells_[static_cast<std::size_t>(count[bin]++)] = cells[k]; });
    }
}

std::array<label, 3> CellLocator::bin_of(const Vec3& x) const {
    std::array<label, 3> ijk{};
    for (int d = 0; d < 3; ++d) {
        const auto i = static_cast<label>(std::floor((x[d] - lo_[d]) * inv_size_[d]));
        ijk[static_cast<std::size_t>(d)] = std::clamp<label>(i, 0, n_[static_cast<std::size_t>(d)] - 1);
    }
    return ijk;
}

std::size_t CellLocator::bin_index(const std::array<label, 3>& ijk) const {
    return static_cast<std::size_t>(ijk[0]) +
           static_cast<std::size_t>(n_[0]) * (static_cast<std::size_t>(ijk[1]) + static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(ijk[2]));
}

bool CellLocator::contains(label c, const Vec3& x) const {
    const auto off = mesh_.cell_face_offsets();
    const auto faces = mesh_.cell_face_labels();
    const auto own = mesh_.owner();
    const scalar tol = 1e-9 * cell_size_[static_cast<std::size_t>(c)];
    for (auto k = off[static_cast<std::size_t>(c)]; k < off[static_cast<std::size_t>(c) + 1]; ++k) {
        const auto f = static_cast<std::size_t>(faces[static_cast<std::size_t>(k)]);
        Vec3 n = mesh_.face_areas()[f] / mesh_.face_mag_areas()[f];
        if (own[f] != c) n = -n;
        if (dot(x - mesh_.face_centres()[f], n) > tol) return false;
    }
    return true;
}

std::optional<label> CellLocator::locate(const Vec3& x, label hint) const {
    if (bin_cells_.empty()) return std::nullopt;
    for (int d = 0; d < 3; ++d) {
        if (x[d] < lo_[d] || x[d] > hi_[d]) return std::nullopt;
    }
    if (hint >= 0 && cell_size_[static_cast<std::size_t>(hint)] > 0 && contains(hint, x)) return hint;
    const std::size_t bin = bin_index(bin_of(x));
    for (auto k = bin_offsets_[bin]; k < bin_offsets_[bin + 1]; ++k) {
        const label c = bin_cells_[static_cast<std::size_t>(k)];
        if (contains(c, x)) return c;
    }
    return std::nullopt;
}

}  // namespace froude::overset
