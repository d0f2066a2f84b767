// liboverset: component grids, hole cutting, fringes, donors and weights on small blockMesh meshes
// (a background and a component block, disjoint, overlapping in space).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "../core/test_helpers.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/time.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/overset/connectivity.hpp"
#include "froude/overset/wall_side.hpp"
#include "overset_grids.hpp"

using namespace froude;
using namespace froude::overset;
using namespace froude::overset::test_grids;

namespace {

/// Largest |interpolated - exact| over the receptors of the field f(x).
template <class F>
scalar interpolation_error(const Overset& o, F f) {
    std::vector<scalar> v(static_cast<std::size_t>(o.mesh.n_cells()));
    const auto C = o.mesh.cell_centres();
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = f(C[c]);
    interpolate_receptors<scalar>(*o.coupling, v);
    scalar e = 0;
    for (const label r : o.coupling->receptors) e = std::max(e, std::abs(v[static_cast<std::size_t>(r)] - f(C[static_cast<std::size_t>(r)])));
    return e;
}

}  // namespace

TEST(OversetConnectivity, FringesSurroundHolesAndDonorsLieInTheOtherGrid) {
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), {});
    EXPECT_EQ(o.report.orphans, 0);
    EXPECT_GT(o.report.holes, 0);
    const auto& t = o.coupling->types;
    const auto own = o.mesh.owner();
    const auto nei = o.mesh.neighbour();
    for (std::size_t f = 0; f < nei.size(); ++f) {  // a calculated cell never sees a hole
        const bool ch = t[static_cast<std::size_t>(own[f])] == CellType::calculated && t[static_cast<std::size_t>(nei[f])] == CellType::hole;
        const bool hc = t[static_cast<std::size_t>(own[f])] == CellType::hole && t[static_cast<std::size_t>(nei[f])] == CellType::calculated;
        ASSERT_FALSE(ch || hc) << "face " << f;
    }
    for (std::size_t k = 0; k < o.coupling->n_receptors(); ++k) {
        const label r = o.coupling->receptors[k];
        scalar sum = 0;
        for (auto j = o.coupling->offsets[k]; j < o.coupling->offsets[k + 1]; ++j) {
            const label d = o.coupling->donors[static_cast<std::size_t>(j)];
            EXPECT_NE(o.grids.zone(d), o.grids.zone(r));
            EXPECT_NE(t[static_cast<std::size_t>(d)], CellType::hole);
            sum += o.coupling->weights[static_cast<std::size_t>(j)];
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
    }
    // Every cell of the component's outer layers is a receptor (its overset boundary).
    for (const label c : o.grids.cells(1))
        if (o.grids.layer(c) <= 2) {
            EXPECT_EQ(t[static_cast<std::size_t>(c)], CellType::interpolated);
        }
}

TEST(OversetConnectivity, WithoutPriorityHolesOnlyTheComponentsFringeIsInterpolated) {
    // priorityHoles no (OpenFOAM's inverseDistance stencil): a wall-less component cuts nothing, the
    // background stays whole and calculated, and the component's outer layers take its values.
    ConnectivitySettings s;
    s.priority_holes = false;
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), s);
    EXPECT_EQ(o.report.holes, 0);
    EXPECT_EQ(o.report.orphans, 0);
    for (const label c : o.grids.cells(0)) ASSERT_EQ(o.coupling->types[static_cast<std::size_t>(c)], CellType::calculated) << "background cell " << c;
    for (const label c : o.grids.cells(1)) {
        const CellType expected = o.grids.layer(c) <= 2 ? CellType::interpolated : CellType::calculated;
        ASSERT_EQ(o.coupling->types[static_cast<std::size_t>(c)], expected) << "component cell " << c;
    }
    const Overset cut(channel_dict(80, 20, 31, 15, 0.3), {});
    EXPECT_GT(cut.report.holes, 0);  // the default cuts the background under the component
}

TEST(OversetConnectivity, LeastSquaresIsExactForLinearFields) {
    ConnectivitySettings s;
    s.method = WeightMethod::least_squares;
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), s);
    const scalar e = interpolation_error(o, [](const Vec3& x) { return 2.0 + 3.0 * x[0] - 1.5 * x[1]; });
    std::cout << "linear field, largest receptor error: " << e << "\n";
    EXPECT_LT(e, 1e-12);
}

TEST(OversetConnectivity, LeastSquaresConvergesAtSecondOrderOnQuadraticFields) {
    ConnectivitySettings s;
    s.method = WeightMethod::least_squares;
    auto quadratic = [](const Vec3& x) { return x[0] * x[0] + 2.0 * x[0] * x[1] - x[1] * x[1]; };
    const scalar coarse = interpolation_error(Overset(channel_dict(40, 10, 16, 8, 0.3), s), quadratic);
    const scalar fine = interpolation_error(Overset(channel_dict(80, 20, 32, 16, 0.3), s), quadratic);
    std::cout << "quadratic field, largest receptor error: " << coarse << " (coarse), " << fine << " (fine), ratio " << coarse / fine << "\n";
    EXPECT_GT(coarse / fine, 3.0) << coarse << " " << fine;  // 4 for second order
}

TEST(OversetConnectivity, InverseDistanceWeightsArePositive) {
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), {});
    EXPECT_GT(o.report.min_weight, 0.0);
    EXPECT_LT(interpolation_error(o, [](const Vec3&) { return 1.0; }), 1e-14);
}

TEST(OversetCoupledSolve, LaplaceEquationKeepsTheLinearSolutionAcrossTheFringes) {
    // laplacian(T) = 0 between T = 4 at the inlet (x = 0) and T = 0 at the outlet (x = 4), zero
    // gradient on the walls: T = 4 - x. With least-squares weights the receptors' rows are exact for
    // it and the finite-volume rows too (orthogonal meshes), so the coupled solution is exact.
    ConnectivitySettings s;
    s.method = WeightMethod::least_squares;
    Overset o(channel_dict(40, 10, 16, 8, 0.3), s);
    RunControl rc;
    rc.delta_t = 1;
    rc.end_time = 1;
    Time time(rc, 0);
    const Dict schemes = parse_dictionary("ddtSchemes { default Euler; } gradSchemes { default Gauss linear; } divSchemes { default none; } "
                                          "laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; } "
                                          "snGradSchemes { default corrected; }", "fvSchemes");
    FvContext fv(o.mesh, schemes, time);
    fv.set_cell_coupling(o.coupling);
    BcRegistries bcs;
    register_bcs(bcs);
    const Dict file = parse_dictionary(R"(FoamFile { class volScalarField; object T; } dimensions [0 0 0 0 0 0 0]; internalField uniform 0;
boundaryField { inlet { type fixedValue; value uniform 4; } outlet { type fixedValue; value uniform 0; } walls { type zeroGradient; }
overset { type overset; } frontAndBack { type empty; } })", "0/T");
    auto T = vol_field_from_file<scalar>("T", file, o.mesh, bcs);
    const auto solvers = parse_dictionary("T { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; maxIter 2000; }", "fvSolution");
    auto eq = fvm::laplacian(fv, 1.0, T, "laplacian(T)");
    eq.solve(SolverControls::from_dict(solvers, "T"));
    const auto C = o.mesh.cell_centres();
    scalar err = 0;
    for (std::size_t c = 0; c < C.size(); ++c)
        if (o.coupling->types[c] != CellType::hole) err = std::max(err, std::abs(T.cells()[c] - (4.0 - C[c][0])));
    std::cout << "coupled Laplace solve, largest error: " << err << "\n";
    EXPECT_LT(err, 1e-9);
}

namespace {

/// The blocks of an O-grid (cellZone `zone`) round a cylinder wall of radius r0 centred at (cx, 0),
/// out to radius r1: 4 blocks of nr x nq cells, corners at 45 degrees, vertex labels from `base`.
struct OGrid {
    std::string vertices, blocks, edges, wall, overset, empty;
};
OGrid o_grid(double cx, double r0, double r1, int nr, int nq, const std::string& zone, int base) {
    OGrid g;
    auto pt = [cx](double r, double a, double z) {
        return "(" + std::to_string(cx + r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " " + std::to_string(z) + ")";
    };
    const double q = std::atan(1.0), half = 2 * q;
    for (double z : {0.0, 1.0})
        for (double r : {r0, r1})
            for (int k = 0; k < 4; ++k) g.vertices += " " + pt(r, q + k * half, z);
    auto w = [base](int z, int outer, int k) { return base + 8 * z + 4 * outer + (k % 4); };
    auto face = [](int a, int b2, int c, int d) { return "(" + std::to_string(a) + " " + std::to_string(b2) + " " + std::to_string(c) + " " + std::to_string(d) + ") "; };
    for (int k = 0; k < 4; ++k) {
        const int b[8] = {w(0, 0, k), w(0, 1, k), w(0, 1, k + 1), w(0, 0, k + 1), w(1, 0, k), w(1, 1, k), w(1, 1, k + 1), w(1, 0, k + 1)};
        g.blocks += "  hex (";
        for (int i = 0; i < 8; ++i) g.blocks += std::to_string(b[i]) + (i < 7 ? " " : "");
        g.blocks += ") " + zone + " (" + std::to_string(nr) + " " + std::to_string(nq) + " 1) simpleGrading (1 1 1)\n";
        for (int z = 0; z < 2; ++z)
            for (int o = 0; o < 2; ++o)
                g.edges += "  arc " + std::to_string(w(z, o, k)) + " " + std::to_string(w(z, o, k + 1)) + " " + pt(o ? r1 : r0, q + (k + 0.5) * half, z) + "\n";
        g.wall += face(w(0, 0, k), w(1, 0, k), w(1, 0, k + 1), w(0, 0, k + 1));
        g.overset += face(w(0, 1, k), w(0, 1, k + 1), w(1, 1, k + 1), w(1, 1, k));
        g.empty += face(b[0], b[3], b[2], b[1]) + face(b[4], b[5], b[6], b[7]);
    }
    return g;
}

/// A 2-D background [-3,3]^2 of n x n cells and O-grids (cellZones "component", "componentB", ...)
/// round cylinders of radius 0.5 at (cx_i, 0), out to radius r1.
std::string cylinders_dict(int n, int nr, int nq, const std::vector<double>& cx, double r1 = 1.5) {
    std::string v = "vertices ((-3 -3 0) (3 -3 0) (3 3 0) (-3 3 0) (-3 -3 1) (3 -3 1) (3 3 1) (-3 3 1)";
    std::string blocks = "blocks ( hex (0 1 2 3 4 5 6 7) (" + std::to_string(n) + " " + std::to_string(n) + " 1) simpleGrading (1 1 1)\n";
    std::string edges = "edges (\n", wall, overset, empty;
    for (std::size_t i = 0; i < cx.size(); ++i) {
        const OGrid g = o_grid(cx[i], 0.5, r1, nr, nq, i == 0 ? "component" : "componentB", 8 + 16 * static_cast<int>(i));
        v += g.vertices;
        blocks += g.blocks;
        edges += g.edges;
        wall += g.wall;
        overset += g.overset;
        empty += g.empty;
    }
    return v + ");\n" + blocks + ");\n" + edges + ");\n"
           "boundary ( sides { type patch; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }\n"
           "  cylinder { type wall; faces (" + wall + "); }\n  overset { type overset; faces (" + overset + "); }\n"
           "  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7) " + empty + "); } );\n";
}

std::string cylinder_dict(int n, int nr, int nq) { return cylinders_dict(n, nr, nq, {0.0}); }

scalar radius(const Vec3& x) { return std::hypot(x[0], x[1]); }

}  // namespace

TEST(OversetWallSide, SignedDistanceToTheCylinderWall) {
    const PolyMesh mesh = block_mesh(parse_dictionary(cylinder_dict(12, 6, 16), "blockMeshDict"));
    const label p = mesh.find_patch("cylinder");
    std::vector<label> faces;
    for (label f = mesh.patches()[static_cast<std::size_t>(p)].start; f < mesh.patches()[static_cast<std::size_t>(p)].start + mesh.patches()[static_cast<std::size_t>(p)].size; ++f) faces.push_back(f);
    const WallSide side(mesh, faces);
    // 64 facets on a circle of radius 0.5: the polygon lies within 0.5 (1 - cos(pi/64)) = 6e-4 of it.
    for (double r : {0.05, 0.3, 0.45, 0.55, 0.8, 2.0}) {
        for (double a : {0.1, 1.3, 2.9, 4.4}) {
            const scalar d = side.signed_distance({r * std::cos(a), r * std::sin(a), 0.37});
            EXPECT_NEAR(d, 0.5 - r, 1e-3) << "r " << r << " angle " << a;
        }
    }
}

TEST(OversetConnectivity, TheCylinderCutsItsHoleAndTheFringesFindDonors) {
    const Overset o(cylinder_dict(60, 10, 16), {});
    EXPECT_EQ(o.report.orphans, 0);
    const auto C = o.mesh.cell_centres();
    for (const label c : o.grids.cells(0)) {  // the background: inside the wall always a hole
        const scalar r = radius(C[static_cast<std::size_t>(c)]);
        const CellType t = o.coupling->types[static_cast<std::size_t>(c)];
        if (r < 0.5) {
            EXPECT_EQ(t, CellType::hole) << c;
        }
        if (r > 1.6) {
            EXPECT_EQ(t, CellType::calculated) << c;
        }
    }
    for (const label c : o.grids.cells(1)) EXPECT_NE(o.coupling->types[static_cast<std::size_t>(c)], CellType::hole) << c;
}

TEST(OversetConnectivity, TwoBodiesOneAndAHalfCellsApart) {
    // Two cylinders whose walls are 1.5 background cells (0.15) apart, each in its own O-grid out to
    // r = 1 (the O-grids overlap each other): every grid's cells inside the other body are holes,
    // each O-grid keeps its cells beside its own wall, and every receptor finds a donor (before the
    // covered grid's cells near a body hole were kept, 24 receptors of the second O-grid round the
    // first body were orphans).
    const double gap = 0.15, cx = 0.5 + 0.5 * gap;
    const Overset o(cylinders_dict(60, 10, 24, {-cx, cx}, 1.0), {});
    EXPECT_EQ(o.report.orphans, 0);
    const auto C = o.mesh.cell_centres();
    for (label c = 0; c < o.mesh.n_cells(); ++c) {
        const Vec3& x = C[static_cast<std::size_t>(c)];
        const label z = o.grids.zone(c);
        const bool in_a = std::hypot(x[0] + cx, x[1]) < 0.5, in_b = std::hypot(x[0] - cx, x[1]) < 0.5;
        const CellType t = o.coupling->types[static_cast<std::size_t>(c)];
        if ((in_a && z != 1) || (in_b && z != 2)) {
            EXPECT_EQ(t, CellType::hole) << "cell " << c << " of grid " << z << " inside a body";
        }
        // Each O-grid keeps its cells beside its own wall (two of its cells, 0.1), also where the
        // other, higher-priority O-grid covers them: the gap between the walls is solved by both.
        const scalar from_a = std::hypot(x[0] + cx, x[1]) - 0.5, from_b = std::hypot(x[0] - cx, x[1]) - 0.5;
        if ((z == 1 && from_a < 0.1 && !in_b) || (z == 2 && from_b < 0.1 && !in_a)) {
            EXPECT_NE(t, CellType::hole) << "cell " << c << " of grid " << z << " beside its own wall";
        }
    }
}

TEST(OversetConnectivity, AComponentTouchingTheWallHasNoOrphans) {
    // The component's lower side lies on the channel's bottom wall (a hull box near the sea bed).
    const Overset o(channel_dict(80, 20, 31, 15, 0.0, 1.43, 2.57, 0.0, 0.54), {});
    EXPECT_EQ(o.report.orphans, 0);
    EXPECT_GT(o.report.holes, 0);
}

TEST(OversetConnectivity, ReceptorsOutsideTheBackgroundAreOrphans) {
    // The component sticks out through the top of the channel (y = 1): its receptors above y = 1
    // have no donor. Counted, located and turned calculated; more than maxOrphans stops the update.
    ConnectivitySettings s;
    s.max_orphans = 1000;
    const Overset o(channel_dict(80, 20, 31, 15, 0.0, 1.43, 2.57, 0.6, 1.3), s);
    ASSERT_GT(o.report.orphans, 0);
    const auto C = o.mesh.cell_centres();
    for (const label c : o.report.orphan_cells) {
        EXPECT_GT(C[static_cast<std::size_t>(c)][1], 1.0) << c;
        EXPECT_EQ(o.coupling->types[static_cast<std::size_t>(c)], CellType::calculated);
    }
    for (const label r : o.coupling->receptors) EXPECT_LT(C[static_cast<std::size_t>(r)][1], 1.0 + 1e-9) << r;
    s.max_orphans = 0;
    const std::string e = test::error_of([&] { Overset(channel_dict(80, 20, 31, 15, 0.0, 1.43, 2.57, 0.6, 1.3), s); });
    EXPECT_NE(e.find("orphans (receptors with no donor in another grid), more than maxOrphans 0"), std::string::npos) << e;
    EXPECT_NE(e.find("(zone 1) at ("), std::string::npos) << e;
}
