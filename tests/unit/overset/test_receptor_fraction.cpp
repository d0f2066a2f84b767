// libvof on overset meshes: a receptor's phase fraction from the plane its donors' interface
// defines (receptor_fraction.hpp) against the weighted mean of the donors' fractions, on a level and
// a tilted free surface through a background and a rotated component grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "froude/core/mesh/cell_clipping.hpp"
#include "froude/vof/receptor_fraction.hpp"
#include "overset_grids.hpp"

using namespace froude;
using namespace froude::overset;
using namespace froude::overset::test_grids;

namespace {

/// Each cell's exact fraction below the plane n . x <= d.
std::vector<scalar> exact_fractions(const PolyMesh& mesh, const Vec3& n, scalar d) {
    std::vector<scalar> a(static_cast<std::size_t>(mesh.n_cells()));
    for (label c = 0; c < mesh.n_cells(); ++c) a[static_cast<std::size_t>(c)] = clipped_volume(mesh, c, HalfSpace{n, d}) / mesh.cell_volumes()[static_cast<std::size_t>(c)];
    return a;
}

struct Errors {
    scalar largest = 0, mean = 0;  ///< over the receptors whose exact fraction is not 0 or 1
    scalar zone0 = 0, zone1 = 0;   ///< the largest in the background's and the component's fringes
};

Errors receptor_errors(const Overset& o, const std::vector<scalar>& exact, const std::vector<scalar>& got) {
    Errors e;
    int n = 0;
    for (const label r : o.coupling->receptors) {
        const auto i = static_cast<std::size_t>(r);
        if (exact[i] <= 1e-12 || exact[i] >= 1 - 1e-12) continue;
        const scalar err = std::abs(got[i] - exact[i]);
        e.largest = std::max(e.largest, err);
        scalar& zone_largest = o.coupling->zones[i] == 0 ? e.zone0 : e.zone1;
        zone_largest = std::max(zone_largest, err);
        e.mean += err;
        ++n;
    }
    if (n > 0) e.mean /= n;
    return e;
}

}  // namespace

TEST(ReceptorFractions, ALevelSurfaceFromCartesianDonorsIsExact) {
    // A level surface y = 0.537 (not on a grid line) through the background (0.05 m cells) and a
    // component rotated 0.3 rad; every cell holds its exact fraction. Cartesian donors' fractions
    // vary with y alone, so the plane they give is the surface and the component's receptors get
    // their own cells' fractions exactly; the rotated donors' gradient tilts the background's
    // receptors' plane (by up to 15 degrees), still several times closer than the weighted mean,
    // which is wrong by up to 0.4.
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), {});
    const std::vector<scalar> exact = exact_fractions(o.mesh, Vec3{0, 1, 0}, 0.537);
    std::vector<scalar> weighted = exact, plane = exact;
    interpolate_receptors<scalar>(*o.coupling, weighted);
    reconstruct_receptor_fractions(o.mesh, *o.coupling, plane);
    const Errors w = receptor_errors(o, exact, weighted), p = receptor_errors(o, exact, plane);
    std::cout << "level surface, receptors' fraction error: weighted mean largest " << w.largest << " (mean " << w.mean << "); plane largest "
              << p.largest << " (mean " << p.mean << "), component's fringe " << p.zone1 << ", background's " << p.zone0 << "\n";
    EXPECT_GT(w.largest, 0.1);  // the mean of cell fractions is another cell's fraction
    EXPECT_LT(p.zone1, 1e-9);
    EXPECT_LT(p.largest, 0.15);
    EXPECT_LT(p.mean, 0.25 * w.mean);
}

TEST(ReceptorFractions, ATiltedSurfaceToo) {
    // The surface tilted by 0.2 rad: several times closer than the weighted mean, every fraction in [0, 1].
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), {});
    const Vec3 n{std::sin(0.2), std::cos(0.2), 0};
    const std::vector<scalar> exact = exact_fractions(o.mesh, n, dot(n, Vec3{2, 0.52, 0}));
    std::vector<scalar> weighted = exact, plane = exact;
    interpolate_receptors<scalar>(*o.coupling, weighted);
    reconstruct_receptor_fractions(o.mesh, *o.coupling, plane);
    const Errors w = receptor_errors(o, exact, weighted), p = receptor_errors(o, exact, plane);
    std::cout << "tilted surface, receptors' fraction error: weighted mean largest " << w.largest << " (mean " << w.mean << "); plane largest "
              << p.largest << " (mean " << p.mean << ")\n";
    EXPECT_LT(p.mean, 0.3 * w.mean);
    for (const label r : o.coupling->receptors) {
        EXPECT_GE(plane[static_cast<std::size_t>(r)], 0.0);
        EXPECT_LE(plane[static_cast<std::size_t>(r)], 1.0);
    }
}

TEST(ReceptorFractions, AwayFromTheInterfaceTheWeightedMeanStands) {
    // All water or all air in a stencil: the receptor takes the weighted mean (0 or 1), and a smooth
    // fraction field without a bulk phase is bounded by its donors.
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), {});
    std::vector<scalar> all(static_cast<std::size_t>(o.mesh.n_cells()), 1.0);
    reconstruct_receptor_fractions(o.mesh, *o.coupling, all);
    for (const label r : o.coupling->receptors) EXPECT_NEAR(all[static_cast<std::size_t>(r)], 1.0, 1e-14);
    std::vector<scalar> smooth(all.size());
    const auto C = o.mesh.cell_centres();
    for (std::size_t c = 0; c < smooth.size(); ++c) smooth[c] = 0.3 + 0.1 * C[c][1];
    std::vector<scalar> got = smooth;
    reconstruct_receptor_fractions(o.mesh, *o.coupling, got);
    for (std::size_t k = 0; k < o.coupling->receptors.size(); ++k) {
        const auto r = static_cast<std::size_t>(o.coupling->receptors[k]);
        scalar lo = 1, hi = 0;
        for (auto j = static_cast<std::size_t>(o.coupling->offsets[k]); j < static_cast<std::size_t>(o.coupling->offsets[k + 1]); ++j) {
            lo = std::min(lo, smooth[static_cast<std::size_t>(o.coupling->donors[j])]);
            hi = std::max(hi, smooth[static_cast<std::size_t>(o.coupling->donors[j])]);
        }
        EXPECT_GE(got[r], lo - 1e-15);
        EXPECT_LE(got[r], hi + 1e-15);
    }
}
