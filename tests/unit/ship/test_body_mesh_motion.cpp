// Bodies moving mesh pieces (BodyMeshMotion): which cells follow a body, the pose they take from the
// body's state, and the errors of a description that cannot work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/ship/body_mesh_motion.hpp"
#include "froude/ship/motion_state_io.hpp"
#include "froude/ship/sixdof_input.hpp"
#include "froude/sixdof/state_record.hpp"

using namespace froude;
namespace fs = std::filesystem;

namespace {

// Two boxes that share no point: a "background" (2 x 2 x 1 cells) and a "body" grid (3 x 1 x 1) at x in [3, 4].
const char* two_boxes = R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1)
          (3 0 0) (4 0 0) (4 1 0) (3 1 0) (3 0 1) (4 0 1) (4 1 1) (3 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (2 2 1) simpleGrading (1 1 1) hex (8 9 10 11 12 13 14 15) (3 1 1) simpleGrading (1 1 1));
boundary ( hull { type wall; faces ((8 12 15 11)); } deck { type wall; faces ((11 15 14 10)); } );
)";

std::string description(const std::string& bodies, const std::string& extra = "rho rhoInf; rhoInf 1000;") {
    return "dynamicFvMesh dynamicOversetFvMesh;\nmotionSolver rigidBodyMotion;\nrigidBodyMotionCoeffs\n{\n    solver { type Newmark; }\n    " +
           extra + "\n    bodies\n    {\n" + bodies + "\n    }\n}\n";
}

const std::string hull_body = R"(
        ship
        {
            type rigidBody; parent root; centreOfMass (0 0 0); mass 2; inertia (1 0 0 1 0 1);
            transform (1 0 0 0 1 0 0 0 1) (3.5 0.5 0.5);
            joint { type composite; joints ( { type Py; } { type Rz; } ); }
            patches (hull deck);
        })";

struct TestCase {
    fs::path dir;
    explicit TestCase(const std::string& dynamic_mesh_dict, const std::string& name) : dir(fs::temp_directory_path() / ("froude_body_mesh_" + name)) {
        fs::remove_all(dir);
        fs::create_directories(dir / "constant");
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "0");
        write_poly_mesh(block_mesh(parse_dictionary(two_boxes, "blockMeshDict")), dir / "constant" / "polyMesh");
        std::ofstream(dir / "constant" / "dynamicMeshDict") << "FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }\n"
                                                            << dynamic_mesh_dict;
    }
};

std::string error_of(const TestCase& tc, const std::string& start = "0") {
    Case cs(tc.dir);
    const PolyMesh mesh = read_poly_mesh(tc.dir / "constant" / "polyMesh");
    std::ostringstream out;
    Log log(out, false);
    try {
        ship::BodyMeshMotion bm(cs, mesh, start, 0.0, log);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "<no error>";
}

}  // namespace

TEST(BodyMeshMotion, TheBodyMovesThePieceOfMeshHoldingItsPatchesAsItsStateSays) {
    const TestCase tc(description(hull_body), "pose");
    Case cs(tc.dir);
    ASSERT_TRUE(ship::BodyMeshMotion::requested(cs));
    const PolyMesh mesh = read_poly_mesh(tc.dir / "constant" / "polyMesh");
    std::ostringstream out;
    Log log(out, false);
    {
        const ship::BodyMeshMotion bm(cs, mesh, "0", 0.0, log);
        ASSERT_EQ(bm.mesh_motion().zones().size(), 1U);
        const auto& zone = bm.mesh_motion().zones()[0];
        EXPECT_EQ(zone.cells, (std::vector<label>{4, 5, 6}));  // the body grid's three cells, not the background's four
        EXPECT_EQ(zone.points.size(), 16U);
        const RigidPose pose = zone.motion->pose(0.0);  // the reference state: where the mesh is
        EXPECT_LT(mag(pose.place(Vec3(3.2, 0.1, 0.9)) - Vec3(3.2, 0.1, 0.9)), 1e-15);
    }
    // A state with the body 0.3 m up and turned 0.2 rad about z (about its frame's origin), moving.
    ship::MotionStateFile state;
    const auto in = ship::read_rigid_body_motion(cs.dict("constant/dynamicMeshDict"), sixdof::Vec3::Zero());
    sixdof::State s = in.tree.reference_state();
    s.t = 1;
    s.q << 0.3, 0.2;
    s.v << 0.1, 0.5;
    state.bodies = sixdof::to_record(in.tree, s);
    ship::write_motion_state(tc.dir / "1", "1", state);
    Case cs1(tc.dir);
    const ship::BodyMeshMotion bm(cs1, mesh, "1", 1.0, log);
    const RigidPose pose = bm.mesh_motion().zones()[0].motion->pose(1.0);
    const Vec3 x0(4, 1, 0), origin0(3.5, 0.5, 0.5), origin(3.5, 0.8, 0.5);
    const Vec3 expected = rotate(axis_rotation(Vec3(0, 0, 1), 0.2), x0 - origin0) + origin;
    EXPECT_LT(mag(pose.place(x0) - expected), 1e-14);
    const Vec3 v_expected = Vec3(0, 0.1, 0) + cross(Vec3(0, 0, 0.5), expected - origin);
    EXPECT_LT(mag(pose.velocity(expected) - v_expected), 1e-14);
}

TEST(BodyMeshMotion, DescriptionsThatCannotMoveTheMeshAreErrors) {
    const std::string second = R"(
        rudder
        {
            type rigidBody; parent root; centreOfMass (0 0 0); mass 1; inertia (1 0 0 1 0 1);
            transform (1 0 0 0 1 0 0 0 1) (3.5 0.5 0.5); joint { type Rz; } patches (deck);
        })";
    std::string hull_only = hull_body;
    hull_only.replace(hull_only.find("hull deck"), 9, "hull");
    const std::string both = error_of(TestCase(description(hull_only + second), "both"));
    EXPECT_NE(both.find("bodies 'ship' and 'rudder' would move the same piece of mesh"), std::string::npos) << both;
    std::string misspelt = hull_body;
    misspelt.replace(misspelt.find("hull deck"), 9, "hul");
    const std::string unknown = error_of(TestCase(description(misspelt), "unknown"));
    EXPECT_NE(unknown.find("body 'ship': no patch 'hul'"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("dynamicMeshDict"), std::string::npos) << unknown;
    const std::string rho = error_of(TestCase(description(hull_body, "rho rho;"), "rho"));
    EXPECT_NE(rho.find("a kinematic flow solver needs the density as a value"), std::string::npos) << rho;
    const std::string later = error_of(TestCase(description(hull_body), "later"), "2");
    EXPECT_NE(later.find("holds no rigid-body state"), std::string::npos) << later;
}
