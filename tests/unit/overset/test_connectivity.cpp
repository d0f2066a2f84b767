// liboverset: component grids, hole cutting, fringes, donors and weights on small blockMesh meshes
// (a background and a component block, disjoint, overlapping in space).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../core/test_helpers.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/time.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/overset/connectivity.hpp"
#include "froude/overset/wall_side.hpp"

using namespace froude;
using namespace froude::overset;

namespace {

/// A 2-D background [0,4]x[0,1] of nx x ny cells and a component block (cellZone "component")
/// [x0,x1]x[y0,y1] of mx x my cells, rotated by `angle` (radians) about its centre; the component's
/// sides are an overset patch, the background's top and bottom are walls. With `body`, the
/// component is a ring block around a square hole [bx0,bx1]x[by0,by1] whose sides are walls.
std::string channel_dict(int nx, int ny, int mx, int my, double angle, double x0 = 1.43, double x1 = 2.57, double y0 = 0.23, double y1 = 0.77) {
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    auto rot = [&](double x, double y) {
        const double dx = x - cx, dy = y - cy;
        return std::to_string(cx + std::cos(angle) * dx - std::sin(angle) * dy) + " " + std::to_string(cy + std::sin(angle) * dx + std::cos(angle) * dy);
    };
    std::string v = "vertices ((0 0 0) (4 0 0) (4 1 0) (0 1 0) (0 0 0.1) (4 0 0.1) (4 1 0.1) (0 1 0.1)";
    for (double z : {0.0, 0.1}) {
        v += " (" + rot(x0, y0) + " " + std::to_string(z) + ") (" + rot(x1, y0) + " " + std::to_string(z) + ") (" + rot(x1, y1) + " " +
             std::to_string(z) + ") (" + rot(x0, y1) + " " + std::to_string(z) + ")";
    }
    v += ");\n";
    return v + "blocks ( hex (0 1 2 3 4 5 6 7) (" + std::to_string(nx) + " " + std::to_string(ny) +
           " 1) simpleGrading (1 1 1) hex (8 9 10 11 12 13 14 15) component (" + std::to_string(mx) + " " + std::to_string(my) +
           " 1) simpleGrading (1 1 1) );\n"
           "boundary ( inlet { type patch; faces ((0 4 7 3)); } outlet { type patch; faces ((1 2 6 5)); }\n"
           "  walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }\n"
           "  overset { type overset; faces ((8 12 15 11) (9 10 14 13) (8 9 13 12) (11 15 14 10)); }\n"
           "  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7) (8 11 10 9) (12 13 14 15)); } );\n";
}

std::vector<scalar> zone_ids(const PolyMesh& mesh) {
    std::vector<scalar> z(static_cast<std::size_t>(mesh.n_cells()), 0.0);
    for (const Zone& zone : mesh.cell_zones())
        if (zone.name == "component")
            for (const label c : zone.items) z[static_cast<std::size_t>(c)] = 1.0;
    return z;
}

struct Overset {
    PolyMesh mesh;
    ComponentGrids grids;
    std::shared_ptr<CellCoupling> coupling;
    ConnectivityReport report;
    Overset(const std::string& dict, ConnectivitySettings s)
        : mesh(block_mesh(parse_dictionary(dict, "blockMeshDict"))), grids(mesh, zone_ids(mesh), "zoneID") {
        Connectivity connectivity(grids, s);
        coupling = connectivity.update(report);
    }
};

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

TEST(OversetConnectivity, LeastSquaresIsExactForLinearFields) {
    ConnectivitySettings s;
    s.method = WeightMethod::least_squares;
    const Overset o(channel_dict(80, 20, 31, 15, 0.3), s);
    EXPECT_LT(interpolation_error(o, [](const Vec3& x) { return 2.0 + 3.0 * x[0] - 1.5 * x[1]; }), 1e-12);
}

TEST(OversetConnectivity, LeastSquaresConvergesAtSecondOrderOnQuadraticFields) {
    ConnectivitySettings s;
    s.method = WeightMethod::least_squares;
    auto quadratic = [](const Vec3& x) { return x[0] * x[0] + 2.0 * x[0] * x[1] - x[1] * x[1]; };
    const scalar coarse = interpolation_error(Overset(channel_dict(40, 10, 16, 8, 0.3), s), quadratic);
    const scalar fine = interpolation_error(Overset(channel_dict(80, 20, 32, 16, 0.3), s), quadratic);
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
    EXPECT_LT(err, 1e-9);
}
