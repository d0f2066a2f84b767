#include "froude/vof/receptor_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "froude/core/mesh/cell_clipping.hpp"

namespace froude {

namespace {

constexpr scalar kBulk = 1e-8;  ///< donors within this of 0 or 1 hold no interface

/// Least-squares gradient of alpha over the donors (value and gradient fitted about their mean
/// centre; rank-deficient on 2-D meshes, where the pseudo-inverse leaves the empty direction 0).
Vec3 donor_gradient(std::span<const Vec3> centres, std::span<const scalar> values) {
    Vec3 mean{0, 0, 0};
    scalar a_mean = 0;
    for (std::size_t i = 0; i < centres.size(); ++i) {
        mean = mean + centres[i];
        a_mean += values[i];
    }
    const scalar n = static_cast<scalar>(centres.size());
    mean = mean / n;
    a_mean /= n;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < centres.size(); ++i) {
        const Vec3 d = centres[i] - mean;
        const Eigen::Vector3d e(d[0], d[1], d[2]);
        M += e * e.transpose();
        r += e * (values[i] - a_mean);
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix3d> cod(M);
    cod.setThreshold(1e-9);
    const Eigen::Vector3d g = cod.solve(r);
    return {g(0), g(1), g(2)};
}

/// Range of m . x over the points of the cells.
std::pair<scalar, scalar> extent(const PolyMesh& mesh, std::span<const label> cells, const Vec3& m) {
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    const auto pts = mesh.points();
    scalar lo = 1e300, hi = -1e300;
    for (const label c : cells) {
        for (label k = offsets[static_cast<std::size_t>(c)]; k < offsets[static_cast<std::size_t>(c) + 1]; ++k) {
            for (const label p : mesh.face(faces[static_cast<std::size_t>(k)])) {
                const scalar s = dot(m, pts[static_cast<std::size_t>(p)]);
                lo = std::min(lo, s);
                hi = std::max(hi, s);
            }
        }
    }
    return {lo, hi};
}

/// The offset d of the plane m . x = d whose inner side holds `water` of the cells' volume
/// (monotone in d: regula falsi, Illinois variant, on the bracket of the cells' extent).
scalar plane_offset(const PolyMesh& mesh, std::span<const label> cells, const Vec3& m, scalar water, scalar total) {
    auto [lo, hi] = extent(mesh, cells, m);
    auto held = [&](scalar d) {
        scalar v = 0;
        for (const label c : cells) v += clipped_volume(mesh, c, HalfSpace{m, d});
        return v - water;
    };
    scalar f_lo = -water, f_hi = total - water;
    int side = 0;
    for (int it = 0; it < 60 && hi - lo > 1e-14 * (std::abs(lo) + std::abs(hi) + 1); ++it) {
        const scalar d = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        const scalar f = held(d);
        if (std::abs(f) <= 1e-13 * total) return d;
        if (f < 0) {
            lo = d;
            f_lo = f;
            if (side == -1) f_hi *= 0.5;
            side = -1;
        } else {
            hi = d;
            f_hi = f;
            if (side == 1) f_lo *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (lo + hi);
}

}  // namespace

void reconstruct_receptor_fractions(const PolyMesh& mesh, const CellCoupling& coupling, std::span<scalar> alpha) {
    const auto C = mesh.cell_centres();
    const auto V = mesh.cell_volumes();
    std::vector<label> cells;
    std::vector<Vec3> centres;
    std::vector<scalar> values;
    std::vector<scalar> result(coupling.receptors.size());
    for (std::size_t k = 0; k < coupling.receptors.size(); ++k) {
        const auto first = static_cast<std::size_t>(coupling.offsets[k]), last = static_cast<std::size_t>(coupling.offsets[k + 1]);
        cells.clear();
        centres.clear();
        values.clear();
        scalar mean = 0, water = 0, total = 0, lo = 1, hi = 0;
        bool interface = false;
        for (std::size_t j = first; j < last; ++j) {
            const label d = coupling.donors[j];
            const scalar a = alpha[static_cast<std::size_t>(d)];
            mean += coupling.weights[j] * a;
            cells.push_back(d);
            centres.push_back(C[static_cast<std::size_t>(d)]);
            values.push_back(a);
            water += V[static_cast<std::size_t>(d)] * std::clamp(a, scalar{0}, scalar{1});
            total += V[static_cast<std::size_t>(d)];
            interface |= a > kBulk && a < 1 - kBulk;
            lo = std::min(lo, a);
            hi = std::max(hi, a);
        }
        scalar& out = result[k];
        out = std::clamp(mean, scalar{0}, scalar{1});
        if (!interface && (out <= kBulk || out >= 1 - kBulk)) continue;
        const Vec3 g = donor_gradient(centres, values);
        const scalar mg = mag(g);
        if (!(mg > 0) || cells.size() < 2) continue;
        const Vec3 m = g / (-mg);  // out of the water
        const scalar d = plane_offset(mesh, cells, m, water, total);
        const label r = coupling.receptors[k];
        // Within the donors' range, as the weighted mean is: a plane's value beyond it (a receptor
        // wholly water where every donor holds some air) is an extrapolation, and unbounded ones
        // made the ship-like test case unstable.
        out = std::clamp(clipped_volume(mesh, r, HalfSpace{m, d}) / V[static_cast<std::size_t>(r)], std::max(lo, scalar{0}), std::min(hi, scalar{1}));
    }
    // Written after every receptor is computed: a receptor that donates to another gives it the
    // value it had on entry (the caller's weighted-mean pass).
    for (std::size_t k = 0; k < coupling.receptors.size(); ++k) alpha[static_cast<std::size_t>(coupling.receptors[k])] = result[k];
}

}  // namespace froude
