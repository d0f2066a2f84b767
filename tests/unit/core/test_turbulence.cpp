// The turbulence layer: wall-function formulas, the wall distances, fixing cell values in a
// matrix (the epsilon/omega wall treatment), and the condition errors. The models themselves are
// validated against OpenFOAM cell by cell (tests/validation/pitzDaily) and against flat-plate
// friction (tests/validation/flatPlate).
#include <gtest/gtest.h>

#include <cmath>

#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/zero_gradient.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/triangle_distance.hpp"
#include "froude/core/turbulence/wall_distance.hpp"
#include "froude/core/turbulence/wall_functions.hpp"
#include "test_helpers.hpp"

using namespace froude;
using froude::test::error_of;

namespace {

/// nx x ny x 1 cells on [0, 1] x [0, h], 2-D; the four sides are patches of type `sides`
/// (bottom, top, left, right in that order; with `bottom_left`, bottom and left are one patch).
PolyMesh rectangle(int nx, int ny, double h, const std::string& sides = "wall", bool bottom_left = false) {
    const std::string H = std::to_string(h);
    return block_mesh(parse_dictionary("vertices ((0 0 0) (1 0 0) (1 " + H + " 0) (0 " + H + " 0) (0 0 0.1) (1 0 0.1) (1 " + H + " 0.1) (0 " + H +
                                           " 0.1));\nblocks ( hex (0 1 2 3 4 5 6 7) (" + std::to_string(nx) + " " + std::to_string(ny) +
                                           " 1) simpleGrading (1 1 1) );\nboundary (\n"
                                           "    bottom { type " + sides + "; faces ((0 1 5 4)" + (bottom_left ? " (0 4 7 3)" : "") + "); }\n"
                                           "    top { type " + sides + "; faces ((3 7 6 2)); }\n" +
                                           (bottom_left ? "" : "    left { type " + sides + "; faces ((0 4 7 3)); }\n") +
                                           "    right { type " + sides + "; faces ((1 2 6 5)); }\n"
                                           "    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }\n);\n",
                                       "blockMeshDict"));
}

const Dict& dict(const std::string& text) {
    static std::map<std::string, Dict> dicts;
    auto it = dicts.find(text);
    if (it == dicts.end()) it = dicts.emplace(text, parse_dictionary(text, "0/nut")).first;
    return it->second;
}

}  // namespace

TEST(WallFunctions, YPlusLamIsWhereTheViscousAndLogLawsMeet) {
    const scalar y = y_plus_lam(0.41, 9.8);
    EXPECT_NEAR(y, std::log(9.8 * y) / 0.41, 1e-3);  // 10 fixed-point steps: close to the fixed point
    EXPECT_NEAR(y, 11.53, 0.01);                      // OpenFOAM's value for its defaults
}

TEST(WallFunctions, NutkFollowsTheLogLawAboveYPlusLamAndIsZeroBelow) {
    const PolyMesh mesh = rectangle(2, 2, 1.0);
    const std::vector<scalar> cells(4, 0.0);
    NutkWallFunction nut(mesh, 0, dict("type nutkWallFunction; value uniform 0;"), cells);
    const scalar nu = 1e-5, y = 0.01, Cmu25 = std::pow(0.09, 0.25);
    // k in the wall cells giving y+ = 50 and y+ = 5.
    const auto k50 = std::pow(50 * nu / (Cmu25 * y), 2), k5 = std::pow(5 * nu / (Cmu25 * y), 2);
    const std::vector<scalar> ys(2, y), nus(2, nu), zero(2, 0.0), k{k50, k5, 0, 0};
    NearWallInputs in{ys, nus, zero, zero, zero, k};
    nut.update(in);
    const auto yp = nut.y_plus(in);
    EXPECT_NEAR(yp[0], 50, 1e-9);
    EXPECT_NEAR(nut.values()[0], nu * (50 * 0.41 / std::log(9.8 * 50) - 1), 1e-15);
    EXPECT_EQ(nut.values()[1], 0.0);
}

TEST(WallFunctions, SpaldingGivesTheFrictionVelocityOfItsOwnLaw) {
    // Pick u_tau and y+, build |U_p| from Spalding's law; the condition must find u_tau back (to its
    // 1 % stopping tolerance of OpenFOAM's 10 Newton steps): from nut_w = 0 (the first estimate
    // sqrt(nu |dU/dn|)) near the wall, and kept from the consistent nut_w (the previous iteration's
    // value in a run) anywhere.
    const PolyMesh mesh = rectangle(1, 1, 1.0);
    NutUSpaldingWallFunction nut(mesh, 0, dict("type nutUSpaldingWallFunction; value uniform 0;"), std::vector<scalar>(1, 0.0));
    const scalar nu = 1e-6, ut = 0.2, kappa = 0.41, E = 9.8;
    for (const scalar yp : {1.0, 30.0, 300.0}) {
        const scalar y = yp * nu / ut;
        // u+ from y+ by bisection on Spalding's law.
        scalar lo = 0, hi = 40;
        for (int i = 0; i < 200; ++i) {
            const scalar u = 0.5 * (lo + hi), ku = kappa * u;
            const scalar f = u + (std::exp(ku) - 1 - ku - ku * ku / 2 - ku * ku * ku / 6) / E - yp;
            (f > 0 ? hi : lo) = u;
        }
        const scalar U = 0.5 * (lo + hi) * ut;
        const std::vector<scalar> ys{y}, nus{nu}, grad{U / y}, Up{U}, from_zero{0.0}, consistent{ut * ut / (U / y) - nu};
        if (yp < 100) {
            EXPECT_NEAR(nut.y_plus(NearWallInputs{ys, nus, from_zero, grad, Up, {}})[0], yp, 0.02 * yp) << "y+ " << yp;
        }
        EXPECT_NEAR(nut.y_plus(NearWallInputs{ys, nus, consistent, grad, Up, {}})[0], yp, 0.01 * yp) << "y+ " << yp;
    }
}

TEST(WallFunctions, OnlyOnWallPatches) {
    const PolyMesh mesh = rectangle(2, 2, 1.0, "patch");
    const std::vector<scalar> cells(4, 0.0);
    const std::string e = error_of([&] { NutkWallFunction(mesh, 0, dict("type nutkWallFunction; value uniform 0;"), cells); });
    EXPECT_NE(e.find("a patch of type wall"), std::string::npos) << e;
    EXPECT_NE(error_of([&] { EpsilonWallFunction(mesh, 0, dict("type epsilonWallFunction; Cmu -0.09;"), cells); }).find("must be positive"),
              std::string::npos);
}

TEST(WallDistance, ExactToTheNearestWallAndOnlyToWalls) {
    const PolyMesh mesh = rectangle(5, 4, 0.5);
    const auto d = wall_distance(mesh, Communicator::self());
    for (std::size_t c = 0; c < d.size(); ++c) {
        const Vec3& x = mesh.cell_centres()[c];
        EXPECT_NEAR(d[c], std::min({x[0], 1 - x[0], x[1], 0.5 - x[1]}), 1e-14);
    }
    const PolyMesh open = rectangle(3, 3, 1.0, "patch");
    for (const scalar v : wall_distance(open, Communicator::self())) EXPECT_TRUE(std::isinf(v));
}

TEST(WallDistance, NearWallDistanceOfACornerCellIsItsNearerWall) {
    // 4 x 2 cells of 0.25 x 0.5, bottom and left walls one patch: the corner cell's centre is 0.125
    // from the left wall and 0.25 from the bottom; both its wall faces take 0.125 (OpenFOAM's
    // nearWallDist: the nearest face of the same patch around the face's points). The right wall
    // is another patch: the bottom-right cell's bottom face keeps 0.25.
    const PolyMesh mesh = rectangle(4, 2, 1.0, "wall", true);
    const auto y = near_wall_distance(mesh);
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    const Patch& walls = mesh.patches()[0];
    for (label f = walls.start; f < walls.start + walls.size; ++f) {
        const Vec3& c = mesh.face_centres()[static_cast<std::size_t>(f)];
        const scalar expected = c[0] < 1e-12 || c[0] < 0.25 ? 0.125 : 0.25;
        EXPECT_NEAR(y[static_cast<std::size_t>(f) - n_int], expected, 1e-14) << "face at " << c[0] << " " << c[1];
    }
    EXPECT_NEAR(point_face_distance({0.5, 0.5, 0.5}, std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 0.5, 1e-15);
    EXPECT_NEAR(point_face_distance({2, 0.5, 0}, std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 1.0, 1e-15);
}

TEST(FvMatrix, SetValuesFixesCellsAndKeepsTheRestOfTheSystem) {
    // laplacian(T) = 0 on a row of 5 cells with T = 0 and 1 on the end faces: fixing the middle
    // cell to 0.8 gives two linear pieces, exactly, in the other cells.
    const PolyMesh mesh = rectangle(5, 1, 0.2, "patch");
    const Dict schemes = parse_dictionary(
        "ddtSchemes { default steadyState; } gradSchemes { default Gauss linear; } divSchemes { default none; }"
        " laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; } snGradSchemes { default corrected; }",
        "fvSchemes");
    RunControl rc;
    rc.delta_t = 1;
    rc.end_time = 1;
    const Time time(rc, 0);
    const FvContext fv(mesh, schemes, time);
    const std::vector<scalar> zero(5, 0.0);
    VolField<scalar>::Boundary bcs;
    bcs.push_back(std::make_unique<ZeroGradient<scalar>>(mesh, 0, dict("type zeroGradient;"), zero));
    bcs.push_back(std::make_unique<ZeroGradient<scalar>>(mesh, 1, dict("type zeroGradient;"), zero));
    bcs.push_back(std::make_unique<FixedValue<scalar>>(mesh, 2, dict("type fixedValue; value uniform 0;"), zero));
    bcs.push_back(std::make_unique<FixedValue<scalar>>(mesh, 3, dict("type fixedValue; value uniform 1;"), zero));
    bcs.push_back(std::make_unique<Empty<scalar>>(mesh, 4, dict("type empty;"), zero));
    VolField<scalar> T("T", mesh, {}, zero, std::move(bcs));
    auto eq = fvm::laplacian(fv, 1.0, T, "laplacian(T)");
    const std::vector<label> fixed{2};
    const std::vector<scalar> value{0.8};
    eq.set_values(fixed, value);
    EXPECT_EQ(T.cells()[2], 0.8);
    eq.solve(SolverControls::from_dict(parse_dictionary("T { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; }", "fvSolution"), "T"));
    const scalar expected[5] = {0.16, 0.48, 0.8, 0.88, 0.96};
    for (std::size_t c = 0; c < 5; ++c) EXPECT_NEAR(T.cells()[c], expected[c], 1e-12) << "cell " << c;
}
