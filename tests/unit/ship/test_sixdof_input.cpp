// Case dictionaries -> lib6dof: OpenFOAM's rigidBodyMotion description, and errors at file:line:key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "froude/core/io/parser.hpp"
#include "froude/core/util/error.hpp"
#include "froude/ship/sixdof_input.hpp"
#include "froude/ship/motion_state_io.hpp"
#include "froude/ship/time_function_input.hpp"
#include "froude/core/io/case.hpp"

using namespace froude;

namespace {

// A hull with surge and pitch, a propeller prescribed to spin up and a rudder (the layout of OpenFOAM's
// overInterDyMFoam boatAndPropeller description).
const char* boat = R"(
motionSolver    rigidBodyMotion;
solver { type Newmark; }
accelerationRelaxation 0.4;
nIter 3;
bodies
{
    hull
    {
        type rigidBody; parent root; mass 0.552; inertia (0.0033 0 0 0.01 0 0.0095);
        centreOfMass (0.2857 -0.07 0); transform (1 0 0 0 1 0 0 0 1) (0.2857 -0.07 0);
        joint { type composite; joints ( { type Px; } { type Ry; } ); }
        patches (hullWall); innerDistance 100; outerDistance 200;
    }
    propeller
    {
        type rigidBody; parent hull; centreOfMass (-0.2847 0.03 0); mass 0.0288;
        inertia (7.6e-6 0 0 4.2e-6 0 4.2e-6); transform (1 0 0 0 1 0 0 0 1) (-0.2757 0.03 0);
        joint { type Rx; }
    }
}
restraints
{
    propellerRotation
    {
        type prescribedRotation; body propeller; referenceOrientation (1 0 0 0 1 0 0 0 1); axis (1 0 0);
        omega table ((0 (0 0 0)) (1 (16 0 0)));
    }
}
)";

/// "constant/dynamicMeshDict:N:" for the line of `text` holding `needle`.
std::string at_line_of(const std::string& text, const std::string& needle) {
    const auto n = std::count(text.begin(), text.begin() + static_cast<long>(text.find(needle)), '\n') + 1;
    return "constant/dynamicMeshDict:" + std::to_string(n) + ":";
}

std::string error_of(const std::string& text) {
    const Dict d = parse_dictionary(text, "constant/dynamicMeshDict");
    try {
        (void)ship::read_rigid_body_motion(d, sixdof::Vec3(0, 0, -9.81));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(SixdofInput, ReadsTheBoatAndPropellerDescription) {
    const Dict d = parse_dictionary(boat, "constant/dynamicMeshDict");
    const auto in = ship::read_rigid_body_motion(d, sixdof::Vec3(0, 0, -9.81));
    EXPECT_EQ(in.tree.n_bodies(), 2);
    EXPECT_EQ(in.tree.n_dofs(), 3);
    EXPECT_EQ(in.integrator->type(), "Newmark");
    EXPECT_DOUBLE_EQ(in.acceleration_relaxation, 0.4);
    EXPECT_EQ(in.n_iter, 3);
    const auto& prop = in.tree.dofs()[in.tree.dof_index("propeller", "Rx")];
    ASSERT_FALSE(prop.is_free());
    EXPECT_DOUBLE_EQ(prop.motion->value(0.5), 8.0);   // omega . axis from the table
    EXPECT_EQ(in.tree.bodies()[0].patches, std::vector<std::string>{"hullWall"});
    EXPECT_DOUBLE_EQ(in.tree.nodes()[in.tree.bodies()[0].first_node].X_T.r.x(), 0.2857);
    std::vector<const Entry*> unread;
    d.collect_unread(unread);
    EXPECT_TRUE(unread.empty()) << unread.front()->key();
}

TEST(SixdofInput, ErrorsNameFileLineAndKey) {
    const std::string b = boat;
    std::string e = error_of(std::string(boat).replace(b.find("mass 0.0288"), 11, "mass -1.000"));
    EXPECT_NE(e.find(at_line_of(b, "mass 0.0288")), std::string::npos) << e;
    EXPECT_NE(e.find("must be positive, got -1"), std::string::npos) << e;
    EXPECT_NE(e.find("bodies / propeller / mass"), std::string::npos) << e;
    e = error_of(std::string(boat).replace(std::string(boat).find("parent hull"), 11, "parent hul "));
    EXPECT_NE(e.find("no body named 'hul'; bodies: root, hull, propeller"), std::string::npos) << e;
    EXPECT_NE(e.find("bodies / propeller / parent"), std::string::npos) << e;
    e = error_of(std::string(boat).replace(std::string(boat).find("type Ry;"), 8, "type Rq;"));
    EXPECT_NE(e.find("unknown joint type 'Rq'"), std::string::npos) << e;
    EXPECT_NE(e.find(at_line_of(b, "type Ry;")), std::string::npos) << e;
    e = error_of(std::string(boat).replace(std::string(boat).find("axis (1 0 0)"), 12, "axis (0 0 1)"));
    EXPECT_NE(e.find("body 'propeller' has no revolute DOF about this axis"), std::string::npos) << e;
    e = error_of(std::string(boat).replace(std::string(boat).find("(0.0033 0 0 0.01 0 0.0095)"), 26, "(0.0033 0 0 0.01 0 -0.095)"));
    EXPECT_NE(e.find("bodies / hull / inertia"), std::string::npos) << e;
    EXPECT_NE(e.find("is not positive-definite"), std::string::npos) << e;
}

namespace {

// A towed hull: a floating joint with sway, roll and yaw held, surge prescribed (ramped to 1.668 m/s).
const char* towed = R"(
solver { type RK4; }
bodies
{
    hull
    {
        type rigidBody; parent root; mass 412.73; inertia (40 0 0 921 0 921);
        centreOfMass (0 0 0); transform (1 0 0 0 1 0 0 0 1) (2.929541 0 0.2);
        joint { type floating; }
    }
}
restraints
{
    tow { type prescribedMotion; body hull; dof Px; velocity linearRamp; velocityCoeffs { start 0; duration 2; scale 1.668; } }
    plane { type fixedDofs; body hull; dofs (Py Rx Rz); }
    heaveDamper { type linearDamper; body hull; coeff 8596; }
}
)";

}  // namespace

TEST(SixdofInput, TowedHullWithPrescribedSurgeAndFixedDofs) {
    const Dict d = parse_dictionary(towed, "constant/dynamicMeshDict");
    const auto in = ship::read_rigid_body_motion(d, sixdof::Vec3(0, 0, -9.81));
    EXPECT_EQ(in.integrator->type(), "RK4");
    const auto& t = in.tree;
    const auto& surge = t.dofs()[t.dof_index("hull", "Px")];
    ASSERT_FALSE(surge.is_free());
    EXPECT_DOUBLE_EQ(surge.motion->value(1.0), 0.834);
    EXPECT_DOUBLE_EQ(surge.motion->value(5.0), 1.668);
    for (const char* dof : {"Py", "Rx", "Rz"}) EXPECT_TRUE(t.dofs()[t.dof_index("hull", dof)].fixed) << dof;
    for (const char* dof : {"Pz", "Ry"}) EXPECT_TRUE(t.dofs()[t.dof_index("hull", dof)].is_free()) << dof;
    EXPECT_EQ(in.restraints.size(), 1u);   // the damper; the other two act on the tree
}

TEST(SixdofInput, ConstraintOnAMissingDofNamesTheLine) {
    const std::string b = towed;
    std::string text = b;
    text.replace(text.find("dofs (Py Rx Rz)"), 15, "dofs (Py Rx Rq)");
    const Dict d = parse_dictionary(text, "constant/dynamicMeshDict");
    try {
        (void)ship::read_rigid_body_motion(d, sixdof::Vec3::Zero());
        FAIL();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(at_line_of(b, "dofs (Py Rx Rz)")), std::string::npos) << m;
        EXPECT_NE(m.find("the joint of this body has no DOF 'Rq'; its DOFs: Px, Py, Pz, Rx, Ry, Rz"), std::string::npos) << m;
    }
}

TEST(SixdofInput, TimeFunctions) {
    const Dict d = parse_dictionary(R"(
a 2.5; b constant 3; c table ((0 0) (2 4)); s sine; sCoeffs { frequency 0.5; amplitude 2; level 1; }
w (0 0 16); bad square;
)", "f");
    EXPECT_DOUBLE_EQ(ship::read_time_function(d, "a")->value(7.0), 2.5);
    EXPECT_DOUBLE_EQ(ship::read_time_function(d, "b")->value(7.0), 3.0);
    EXPECT_DOUBLE_EQ(ship::read_time_function(d, "c")->value(1.0), 2.0);
    EXPECT_NEAR(ship::read_time_function(d, "s")->value(0.5), 1.0 + 2.0, 1e-12);   // sin(pi/2)
    EXPECT_DOUBLE_EQ(ship::read_time_function(d, "w", sixdof::Vec3::UnitZ())->value(0.0), 16.0);
    try {
        (void)ship::read_time_function(d, "bad");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown function 'square'"), std::string::npos) << e.what();
    }
}

TEST(MotionStateIo, RoundTripIsExactAndAMissingFileIsAnError) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "froude_motion_state";
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    sixdof::BodySpec hull;
    hull.name = "hull";
    hull.mass = {10.0, sixdof::Vec3::Zero(), sixdof::Mat3::Identity()};
    hull.joints = {"Px", "Pz", "Rs"};
    const auto tree = sixdof::BodyTree::from_specs({hull});
    sixdof::State s = tree.reference_state();
    s.t = 0.1 + 0.2;   // not exactly representable
    s.q << 1.0 / 3.0, -2e-17, 0.9, 0.1, std::sqrt(0.19) - 1e-16, 0.0;
    s.v << 1.5, -0.25, 1e-3, 2e-3, 3e-3;
    ship::MotionStateFile f;
    f.bodies = sixdof::to_record(tree, s);
    f.controllers = {{"speed", {{"integral", 0.123456789012345678}, {"rate", 5.5}}}};
    f.fluid_wrenches = {{"hull", {0.1, -2.0 / 3.0, 1e-300, 4.0, 5e17, -6.25}}};
    ship::write_motion_state(dir / "0.3", "0.3", f);
    Case cs(dir);
    const ship::MotionStateFile r = ship::read_motion_state(cs, "0.3");
    const sixdof::State back = sixdof::from_record(tree, r.bodies);
    EXPECT_EQ(back.t, s.t);
    EXPECT_EQ(back.q, s.q);
    EXPECT_EQ(back.v, s.v);
    EXPECT_EQ(r.controller("speed")[0].second, 0.123456789012345678);
    ASSERT_EQ(r.fluid_wrenches.size(), 1U);
    EXPECT_EQ(r.fluid_wrenches[0].first, "hull");
    EXPECT_EQ(r.fluid_wrenches[0].second, f.fluid_wrenches[0].second);
    try {
        (void)r.controller("rudder");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no saved state for controller 'rudder'"), std::string::npos) << e.what();
    }
    try {
        (void)ship::read_motion_state(cs, "0.6");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("0.6/uniform/rigidBodyMotionState"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("holds no rigid-body state"), std::string::npos) << e.what();
    }
    if (!std::getenv("FROUDE_KEEP_TEST_FILES")) fs::remove_all(dir);
}
