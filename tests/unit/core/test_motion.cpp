// Solid-body motion of mesh zones (motion/): poses and their velocities, the mesh flux's geometric
// conservation, and the errors of dynamicMeshDict.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/motion/mesh_motion.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

Dict dict(const std::string& text) { return parse_dictionary(text, "dynamicMeshDict"); }

/// The velocity a pose reports against a centred difference of the placed point.
scalar velocity_error(const SolidBodyMotion& m, const Vec3& x0, scalar t) {
    const scalar h = 1e-6;
    const Vec3 fd = (m.pose(t + h).place(x0) - m.pose(t - h).place(x0)) / (2 * h);
    const RigidPose p = m.pose(t);
    return mag(p.velocity(p.place(x0)) - fd);
}

/// Two disjoint blocks, 3-D: a box [0,2]^3 and a cellZone "inner" [0.5,1.5]^3 (4 x 3 x 2 cells);
/// `joined`: the zone is [2,3]x[0,2]^2 instead, sharing the box's face x = 2.
PolyMesh two_blocks(bool joined = false) {
    const std::string text = joined
        ? "vertices ((0 0 0) (2 0 0) (2 2 0) (0 2 0) (0 0 2) (2 0 2) (2 2 2) (0 2 2) (3 0 0) (3 2 0) (3 0 2) (3 2 2));\n"
          "blocks ( hex (0 1 2 3 4 5 6 7) (3 3 3) simpleGrading (1 1 1) hex (1 8 9 2 5 10 11 6) inner (4 3 2) simpleGrading (1 2 1) );\n"
          "boundary ( );\n"
        : "vertices ((0 0 0) (2 0 0) (2 2 0) (0 2 0) (0 0 2) (2 0 2) (2 2 2) (0 2 2) (0.5 0.5 0.5) (1.5 0.5 0.5) (1.5 1.5 0.5)"
          " (0.5 1.5 0.5) (0.5 0.5 1.5) (1.5 0.5 1.5) (1.5 1.5 1.5) (0.5 1.5 1.5));\n"
          "blocks ( hex (0 1 2 3 4 5 6 7) (3 3 3) simpleGrading (1 1 1) hex (8 9 10 11 12 13 14 15) inner (4 3 2) simpleGrading (1 2 1) );\n"
          "boundary ( );\n";
    return block_mesh(parse_dictionary(text, "blockMeshDict"));
}

}  // namespace

TEST(SolidBodyMotion, RotatingMotionTurnsAboutItsAxis) {
    const auto m = make_solid_body_motion(dict("solidBodyMotionFunction rotatingMotion; rotatingMotionCoeffs { origin (1 1 0); axis (0 0 2); omega 0.5; }"));
    // A quarter turn at t = pi: (2 1 0) goes to (1 2 0).
    const Vec3 x = m->pose(std::numbers::pi).place({2, 1, 0});
    EXPECT_NEAR(x[0], 1.0, 1e-12);
    EXPECT_NEAR(x[1], 2.0, 1e-12);
    EXPECT_NEAR(x[2], 0.0, 1e-12);
    EXPECT_NEAR(mag(m->pose(1.0).omega - Vec3{0, 0, 0.5}), 0.0, 1e-15);
}

TEST(SolidBodyMotion, EveryMotionsVelocityIsTheRateOfItsPlacement) {
    const char* specs[] = {
        "solidBodyMotionFunction linearMotion; velocity (1 -2 0.5);",
        "solidBodyMotionFunction rotatingMotion; origin (0.3 -1 2); axis (1 1 1); omega 2.5;",
        "solidBodyMotionFunction oscillatingLinearMotion; oscillatingLinearMotionCoeffs { amplitude (0 0.4 0.1); omega 3; }",
        "solidBodyMotionFunction oscillatingRotatingMotion; origin (1 0 0); amplitude (10 20 30); omega 1.7;",
        "solidBodyMotionFunction multiMotion; multiMotionCoeffs { turn { solidBodyMotionFunction rotatingMotion; origin (0 0 0); axis (0 0 1); omega 1; }"
        " heave { solidBodyMotionFunction oscillatingLinearMotion; amplitude (0 0.5 0); omega 2; } }",
        "solidBodyMotionFunction SDA; CofG (0.2 0.1 -0.3); lamda 50; rollAmax 0.22654; rollAmin 0.10472; heaveA 3.79; swayA 2.34; Q 2;"
        " Tp 13.93; Tpn 11.93; dTi 0.059; dTp -0.001;",
    };
    for (const char* spec : specs) {
        const auto m = make_solid_body_motion(dict(spec));
        for (const scalar t : {0.0, 0.37, 2.9}) EXPECT_LT(velocity_error(*m, {0.7, -0.2, 1.3}, t), 1e-8) << spec << " at t = " << t;
    }
}

TEST(SolidBodyMotion, SdaMovesTheTankAsOpenFOAMv1912Does) {
    // OpenFOAM's sloshingTank2D coefficients; the reference poses are fitted to the points v1912's
    // interFoam wrote at t = 1 and 2 s (6 significant digits): roll about x, then sway and heave.
    const auto m = make_solid_body_motion(dict("solidBodyMotionFunction SDA; CofG (0 0 0); lamda 50; rollAmax 0.22654; rollAmin 0.10472;"
                                               " heaveA 3.79; swayA 2.34; Q 2; Tp 13.93; Tpn 11.93; dTi 0.059; dTp -0.001;"));
    struct Reference {
        scalar t, roll, sway, heave;
    };
    for (const Reference& r : {Reference{1, -0.013711015, 0.0022337427, -0.15144876}, Reference{2, 0.033598766, -0.0096758044, -0.00074529601}}) {
        const RigidPose p = m->pose(r.t);
        EXPECT_NEAR(p.place({0, 0, 0})[1], r.sway, 2e-6) << "t = " << r.t;
        EXPECT_NEAR(p.place({0, 0, 0})[2], r.heave, 2e-6) << "t = " << r.t;
        const Vec3 z = p.place({0, 0, 1}) - p.place({0, 0, 0});  // the tank's z axis turned by the roll
        EXPECT_NEAR(std::atan2(-z[1], z[2]), r.roll, 1e-8) << "t = " << r.t;
    }
    const std::string e = test::error_of([] { make_solid_body_motion(dict("solidBodyMotionFunction SDA; CofG (0 0 0); lamda 50; rollAmax 0.2;"
                                                                          " rollAmin 0.1; heaveA 3.79; swayA 2.34; Q 2; Tp 13.93; Tpn 11.93; dTi 0.059; dTp 0;")); });
    EXPECT_NE(e.find("dTp"), std::string::npos) << e;
}

TEST(SolidBodyMotion, AnUnknownFunctionListsTheAvailableOnes) {
    const std::string e = test::error_of([] { make_solid_body_motion(dict("solidBodyMotionFunction spinning;")); });
    EXPECT_NE(e.find("spinning"), std::string::npos) << e;
    EXPECT_NE(e.find("rotatingMotion"), std::string::npos) << e;
}

TEST(MeshMotion, RotatedZoneKeepsItsVolumesAndItsMeshFluxesCloseEveryCell) {
    PolyMesh mesh = two_blocks();
    const auto motion = MeshMotion::from_dict(
        dict("dynamicFvMesh dynamicOversetFvMesh; solver multiSolidBodyMotionSolver; multiSolidBodyMotionSolverCoeffs"
             " { inner { solidBodyMotionFunction rotatingMotion; origin (1 1 1); axis (0.3 0.2 1); omega 1.3; } }"),
        mesh);
    ASSERT_TRUE(motion);
    ASSERT_EQ(motion->zones().size(), 1u);
    EXPECT_EQ(motion->zones()[0].cells.size(), 24u);
    const std::vector<scalar> v0(mesh.cell_volumes().begin(), mesh.cell_volumes().end());
    const scalar t = 0.8;
    motion->move(mesh, t);
    const MeshFaceMotion fm = motion->face_motion(mesh, t);
    std::vector<scalar> net(static_cast<std::size_t>(mesh.n_cells()), 0.0), gross(net.size(), 0.0);
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const auto fi = static_cast<std::size_t>(f);
        const auto o = static_cast<std::size_t>(mesh.owner()[fi]);
        net[o] += fm.flux[fi];
        gross[o] += std::abs(fm.flux[fi]);
        if (f < mesh.n_internal_faces()) {
            const auto n = static_cast<std::size_t>(mesh.neighbour()[fi]);
            net[n] -= fm.flux[fi];
            gross[n] += std::abs(fm.flux[fi]);
        }
        // Planar faces: the flux is the centre's velocity through the area vector.
        EXPECT_NEAR(fm.flux[fi], dot(fm.velocity[fi], mesh.face_areas()[fi]), 1e-12);
    }
    scalar moving_flux = 0;
    for (std::size_t c = 0; c < net.size(); ++c) {
        EXPECT_NEAR(mesh.cell_volumes()[c], v0[c], 1e-13 * v0[c]);
        EXPECT_LE(std::abs(net[c]), 1e-14 + 1e-13 * gross[c]) << "cell " << c;
        moving_flux += gross[c];
    }
    EXPECT_GT(moving_flux, 0.1);  // the zone does move
    // The background stays where it was.
    EXPECT_EQ(fm.flux[0], 0.0);
}

TEST(MeshMotion, StaticSetUpsMoveNothing) {
    const PolyMesh mesh = two_blocks();
    EXPECT_FALSE(MeshMotion::from_dict(dict("dynamicFvMesh staticFvMesh;"), mesh));
    EXPECT_FALSE(MeshMotion::from_dict(dict("dynamicFvMesh dynamicOversetFvMesh;"), mesh));
    EXPECT_FALSE(MeshMotion::from_dict(dict("dynamicFvMesh dynamicOversetFvMesh; solver displacementLaplacian; displacementLaplacianCoeffs { diffusivity uniform 1; }"), mesh));
}

TEST(MeshMotion, ErrorsNameTheZoneAndTheProblem) {
    const PolyMesh joined = two_blocks(true);
    const std::string shared = test::error_of([&] {
        MeshMotion::from_dict(dict("dynamicFvMesh dynamicMotionSolverFvMesh; solver solidBody; solidBodyCoeffs { cellZone inner;"
                                   " solidBodyMotionFunction linearMotion; velocity (1 0 0); }"),
                              joined);
    });
    EXPECT_NE(shared.find("cellZone 'inner' shares point"), std::string::npos) << shared;
    const PolyMesh mesh = two_blocks();
    const std::string missing = test::error_of([&] {
        MeshMotion::from_dict(dict("dynamicFvMesh dynamicOversetFvMesh; solver multiSolidBodyMotionSolver; multiSolidBodyMotionSolverCoeffs"
                                   " { rotor { solidBodyMotionFunction linearMotion; velocity (1 0 0); } }"),
                              mesh);
    });
    EXPECT_NE(missing.find("no cellZone 'rotor'"), std::string::npos) << missing;
    EXPECT_NE(missing.find("inner"), std::string::npos) << missing;
    const std::string solver = test::error_of([&] { MeshMotion::from_dict(dict("dynamicFvMesh dynamicMotionSolverFvMesh; solver sixDoFRigidBodyMotion;"), mesh); });
    EXPECT_NE(solver.find("sixDoFRigidBodyMotion"), std::string::npos) << solver;
    EXPECT_NE(solver.find("multiSolidBodyMotionSolver"), std::string::npos) << solver;
}
