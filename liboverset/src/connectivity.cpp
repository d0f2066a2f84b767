#include "froude/overset/connectivity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "froude/core/mesh/triangle_distance.hpp"
#include "froude/core/util/error.hpp"
#include "froude/overset/cell_locator.hpp"
#include "froude/overset/wall_side.hpp"

namespace froude::overset {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

/// Bounding box of the points of some faces, grown by `margin`.
std::pair<Vec3, Vec3> faces_box(const PolyMesh& mesh, std::span<const label> faces, scalar margin) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const label f : faces) {
        for (const label p : mesh.face(f)) {
            for (int d = 0; d < 3; ++d) {
                lo[d] = std::min(lo[d], mesh.points()[static_cast<std::size_t>(p)][d]);
                hi[d] = std::max(hi[d], mesh.points()[static_cast<std::size_t>(p)][d]);
            }
        }
    }
    for (int d = 0; d < 3; ++d) {
        lo[d] -= margin;
        hi[d] += margin;
    }
    return {lo, hi};
}

/// Cell layers from the holes of `type` through each grid's face neighbours, up to `limit` (holes 0,
/// their neighbours 1, ...); -1 beyond the limit or where no hole is.
std::vector<label> layers_from_holes(const ComponentGrids& grids, const std::vector<CellType>& type, label limit) {
    std::vector<label> dist(type.size(), -1);
    std::deque<label> front;
    for (std::size_t c = 0; c < type.size(); ++c) {
        if (type[c] == CellType::hole) {
            dist[c] = 0;
            front.push_back(static_cast<label>(c));
        }
    }
    while (!front.empty()) {
        const label c = front.front();
        front.pop_front();
        if (dist[static_cast<std::size_t>(c)] >= limit) continue;
        for (const label n : grids.neighbours(c)) {
            if (dist[static_cast<std::size_t>(n)] >= 0) continue;
            dist[static_cast<std::size_t>(n)] = dist[static_cast<std::size_t>(c)] + 1;
            front.push_back(n);
        }
    }
    return dist;
}

bool in_box(const Vec3& x, const std::pair<Vec3, Vec3>& b) {
    for (int d = 0; d < 3; ++d)
        if (x[d] < b.first[d] || x[d] > b.second[d]) return false;
    return true;
}

}  // namespace

std::string ConnectivityReport::summary() const {
    std::string moved;
    if (uncovered > 0 || uncovered_without_donor > 0) {
        moved = ", " + std::to_string(uncovered) + " uncovered" +
                (uncovered_without_donor > 0 ? " (" + std::to_string(uncovered_without_donor) + " without donor, kept)" : std::string());
    }
    return "Overset: " + std::to_string(holes) + " holes, " + std::to_string(receptors) + " receptors, " + std::to_string(orphans) +
           " orphans" + moved + ", min weight " + fixed(min_weight, 4) + "; hole cut " + fixed(seconds_holes, 3) + " s, donors " +
           fixed(seconds_donors, 3) + " s, weights " + fixed(seconds_weights, 3) + " s";
}

Connectivity::Connectivity(const ComponentGrids& grids, ConnectivitySettings settings)
    : grids_(grids), settings_(settings), last_donor_(static_cast<std::size_t>(grids.mesh().n_cells()), -1) {
    if (settings_.n_layers < 1) throw ContractError("overset: nLayers must be at least 1");
}

Connectivity::~Connectivity() = default;

std::shared_ptr<CellCoupling> Connectivity::update(ConnectivityReport& report) {
    const PolyMesh& mesh = grids_.mesh();
    const auto nc = static_cast<std::size_t>(mesh.n_cells());
    const auto C = mesh.cell_centres();
    const label nz = grids_.n_zones();
    auto coupling = std::make_shared<CellCoupling>();
    auto& type = coupling->types;
    type.assign(nc, CellType::calculated);
    report = {};

    // 1. Holes: inside other grids' bodies, then under higher-priority grids.
    auto t0 = Clock::now();
    std::vector<std::unique_ptr<CellLocator>> locators;
    for (label z = 0; z < nz; ++z) locators.push_back(std::make_unique<CellLocator>(mesh, grids_.cells(z)));
    for (label k = 0; k < nz; ++k) {
        const auto walls = grids_.wall_faces(k);
        if (walls.empty()) continue;
        const WallSide side(mesh, walls);
        const auto box = faces_box(mesh, walls, settings_.hole_margin);
        for (std::size_t c = 0; c < nc; ++c) {
            if (grids_.zone(static_cast<label>(c)) == k || !in_box(C[c], box)) continue;
            if (side.signed_distance(C[c]) > -settings_.hole_margin) type[c] = CellType::hole;
        }
    }
    // Under a higher-priority grid k, a cell is cut out when it lies far enough inside k that its own
    // fringe (n of its cells) fits between it and k's fringe (n of k's boundary cells), with a
    // cell to spare: distance to k's overset boundary > n h_c + n h_k + h_c; and not where k's
    // covering cell is within 2n + 1 layers of one of k's body holes (below).
    std::vector<std::unique_ptr<TriangleDistance>> boundary_distance(static_cast<std::size_t>(nz));
    for (label k = 0; k < nz; ++k) {
        std::vector<std::array<Vec3, 3>> triangles;
        for (const label f : grids_.overset_faces(k)) {
            const auto face = mesh.face(f);
            const Vec3 centre = mesh.face_centres()[static_cast<std::size_t>(f)];
            for (std::size_t i = 0; i < face.size(); ++i) {
                triangles.push_back({mesh.points()[static_cast<std::size_t>(face[i])], mesh.points()[static_cast<std::size_t>(face[(i + 1) % face.size()])], centre});
            }
        }
        boundary_distance[static_cast<std::size_t>(k)] = std::make_unique<TriangleDistance>(triangles);
    }
    const auto layers = static_cast<scalar>(settings_.n_layers);
    std::vector<CellType> body_cut = type;
    // Cells of a grid within 2n + 1 layers of its body holes (another grid's wall cuts them): that
    // grid's fringe round the body and a donor layer, which a lower-priority grid must keep live for
    // them (two bodies nearly touching: each grid's cells beside its own wall serve the other's fringe).
    const label near_limit = 2 * settings_.n_layers + 1;
    const std::vector<label> near_body = layers_from_holes(grids_, body_cut, near_limit);
    for (std::size_t c = 0; settings_.priority_holes && c < nc; ++c) {  // priorityHoles no: walls alone cut
        if (type[c] == CellType::hole) continue;
        const label m = grids_.zone(static_cast<label>(c));
        const scalar h = grids_.cell_size(static_cast<label>(c));
        for (label k = m + 1; k < nz; ++k) {
            const auto d = locators[static_cast<std::size_t>(k)]->locate(C[c]);
            if (!d || near_body[static_cast<std::size_t>(*d)] >= 0) continue;  // a body hole of k, or k's fringe round it
            const scalar depth = boundary_distance[static_cast<std::size_t>(k)]->distances(std::span<const Vec3>(&C[c], 1))[0];
            if (depth > layers * h + layers * grids_.boundary_cell_size(k) + h) {
                type[c] = CellType::hole;
                break;
            }
        }
    }
    report.seconds_holes = since(t0);

    // 2. Fringes: n layers beside holes, and at the overset boundaries.
    const std::vector<label> dist = layers_from_holes(grids_, type, settings_.n_layers);
    for (std::size_t c = 0; c < nc; ++c) {
        if (dist[c] > 0) type[c] = CellType::interpolated;
    }
    for (std::size_t c = 0; c < nc; ++c) {
        if (type[c] != CellType::hole && grids_.layer(static_cast<label>(c)) <= settings_.n_layers) type[c] = CellType::interpolated;
    }

    // 3. Donors: in the other grids, higher priority first, calculated before interpolated.
    t0 = Clock::now();
    auto find_donor = [&](std::size_t c) {
        const label m = grids_.zone(static_cast<label>(c));
        label best = -1;
        bool best_calculated = false;
        for (label k = nz - 1; k >= 0; --k) {
            if (k == m) continue;
            const label hint = last_donor_[c] >= 0 && grids_.zone(last_donor_[c]) == k ? last_donor_[c] : -1;
            const auto d = locators[static_cast<std::size_t>(k)]->locate(C[c], hint);
            if (!d || type[static_cast<std::size_t>(*d)] == CellType::hole) continue;
            const bool calc = type[static_cast<std::size_t>(*d)] == CellType::calculated;
            if (best < 0 || (calc && !best_calculated)) {
                best = *d;
                best_calculated = calc;
            }
            if (best_calculated) break;
        }
        last_donor_[c] = best;
        return best;
    };
    std::vector<label> receptors, donor;
    for (std::size_t c = 0; c < nc; ++c) {
        if (type[c] != CellType::interpolated) continue;
        const label best = find_donor(c);
        if (best < 0) {
            report.orphan_cells.push_back(static_cast<label>(c));
            continue;
        }
        receptors.push_back(static_cast<label>(c));
        donor.push_back(best);
    }
    for (const label o : report.orphan_cells) type[static_cast<std::size_t>(o)] = CellType::calculated;  // the stated fallback
    // Cells a moving grid uncovered (holes at the last update, live now) take their first values from donors too.
    std::vector<label> uncovered, uncovered_donor;
    if (last_types_.size() == nc) {
        for (std::size_t c = 0; c < nc; ++c) {
            if (last_types_[c] != CellType::hole || type[c] == CellType::hole) continue;
            const label best = find_donor(c);
            if (best < 0) {
                ++report.uncovered_without_donor;
                continue;
            }
            uncovered.push_back(static_cast<label>(c));
            uncovered_donor.push_back(best);
        }
    }
    report.seconds_donors = since(t0);

    // 4. Weights over the donor and its face neighbours that are not holes.
    t0 = Clock::now();
    std::vector<Vec3> centres;
    std::vector<label> stencil;
    auto add_stencil = [&](label cell, label d, std::vector<label>& donors, std::vector<scalar>& weights, std::vector<label>& offsets) {
        stencil.assign(1, d);
        for (const label n : grids_.neighbours(d))
            if (type[static_cast<std::size_t>(n)] != CellType::hole) stencil.push_back(n);
        centres.clear();
        for (const label s : stencil) centres.push_back(C[static_cast<std::size_t>(s)]);
        const auto w = interpolation_weights(settings_.method, C[static_cast<std::size_t>(cell)], centres);
        for (std::size_t i = 0; i < stencil.size(); ++i) {
            if (w[i] == 0.0) continue;
            donors.push_back(stencil[i]);
            weights.push_back(w[i]);
            report.min_weight = std::min(report.min_weight, w[i]);
        }
        offsets.push_back(static_cast<label>(donors.size()));
    };
    coupling->receptors = receptors;
    coupling->hole_side.resize(receptors.size());
    for (std::size_t k = 0; k < receptors.size(); ++k) coupling->hole_side[k] = dist[static_cast<std::size_t>(receptors[k])] > 0 ? 1 : 0;
    coupling->offsets.assign(1, 0);
    for (std::size_t k = 0; k < receptors.size(); ++k) add_stencil(receptors[k], donor[k], coupling->donors, coupling->weights, coupling->offsets);
    coupling->uncovered = uncovered;
    coupling->uncovered_offsets.assign(1, 0);
    for (std::size_t k = 0; k < uncovered.size(); ++k) {
        add_stencil(uncovered[k], uncovered_donor[k], coupling->uncovered_donors, coupling->uncovered_weights, coupling->uncovered_offsets);
    }
    report.seconds_weights = since(t0);

    // 5. The cells that partition the domain: calculated, not under a calculated cell of a higher-priority grid.
    t0 = Clock::now();
    coupling->owned.assign(nc, 0);
    for (std::size_t c = 0; c < nc; ++c) {
        if (type[c] != CellType::calculated) continue;
        bool covered = false;
        for (label k = grids_.zone(static_cast<label>(c)) + 1; k < nz && !covered; ++k) {
            const auto d = locators[static_cast<std::size_t>(k)]->locate(C[c]);
            covered = d && type[static_cast<std::size_t>(*d)] == CellType::calculated;
        }
        coupling->owned[c] = covered ? 0 : 1;
    }
    report.seconds_donors += since(t0);
    coupling->zones.assign(grids_.zones().begin(), grids_.zones().end());
    report.receptors = static_cast<label>(receptors.size());
    report.uncovered = static_cast<label>(uncovered.size());
    last_types_ = type;
    report.orphans = static_cast<label>(report.orphan_cells.size());
    for (const CellType t : type) report.holes += t == CellType::hole ? 1 : 0;
    if (report.orphans > settings_.max_orphans) {
        std::string where;
        for (std::size_t i = 0; i < std::min<std::size_t>(report.orphan_cells.size(), 10); ++i) {
            const label o = report.orphan_cells[i];
            const Vec3& x = C[static_cast<std::size_t>(o)];
            where += "\n    cell " + std::to_string(o) + " (zone " + std::to_string(grids_.zone(o)) + ") at (" + fixed(x[0], 6) + " " +
                     fixed(x[1], 6) + " " + fixed(x[2], 6) + ")";
        }
        if (report.orphan_cells.size() > 10) where += "\n    ...";
        throw NumericalError("overset: " + std::to_string(report.orphans) + " orphans (receptors with no donor in another grid), more than maxOrphans " +
                             std::to_string(settings_.max_orphans) + ":" + where +
                             "\n  the grids overlap too little for the fringe; enlarge the overlap, reduce nLayers or raise maxOrphans");
    }
    return coupling;
}

}  // namespace froude::overset
