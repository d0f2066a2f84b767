// The coupling API: predict / set_fluid_wrench / correct converges to the monolithic solution, with and
// without relaxation; restore() rolls a step back exactly; constraint forces of a towed hull.
#include <gtest/gtest.h>

#include <cmath>

#include "froude/sixdof/rigid_body_motion.hpp"

using namespace froude::sixdof;

namespace {

BodyTree heave_body() {
    BodySpec s;
    s.name = "hull";
    s.mass = {2.0, Vec3::Zero(), Mat3::Identity()};
    s.joints = {"Pz"};
    return BodyTree::from_specs({s});
}

// A "flow" whose force depends on the pose it is given: a hydrostatic spring with damping.
constexpr double k = 50.0, c = 1.2;
Wrench flow_force(const BodyMotion& m) { return {Vec3(0, 0, -k * m.centre_of_mass.z() - c * m.velocity.z()), Vec3::Zero()}; }

}  // namespace

TEST(RigidBodyMotion, OuterCorrectorsConvergeToTheMonolithicSolution) {
    const double dt = 0.01;
    // Monolithic: the same force as a restraint inside Newmark's own iterations.
    RigidBodyMotion mono(heave_body(), std::make_unique<Newmark>());
    mono.add_restraint(std::make_unique<LinearSpring>(0, Vec3::Zero(), Vec3::Zero(), k, c, 0.0));
    State s0 = mono.tree().reference_state();
    s0.q[0] = 0.1;
    mono.initialise(s0);
    for (const double relax : {1.0, 0.5}) {
        RigidBodyMotion coupled(heave_body(), std::make_unique<Newmark>(), {relax, 1});
        coupled.initialise(s0);
        coupled.set_fluid_wrench(0, flow_force(coupled.motion(0)));
        coupled.initialise(s0);   // start with the flow's wrench at t = 0
        RigidBodyMotion ref(heave_body(), std::make_unique<Newmark>());
        ref.add_restraint(std::make_unique<LinearSpring>(0, Vec3::Zero(), Vec3::Zero(), k, c, 0.0));
        ref.initialise(s0);
        for (int n = 0; n < 100; ++n) {
            ref.predict(dt);
            coupled.predict(dt);
            for (int outer = 0; outer < 60; ++outer) {
                coupled.set_fluid_wrench(0, flow_force(coupled.motion(0)));
                coupled.correct();
            }
        }
        EXPECT_NEAR(coupled.state().q[0], ref.state().q[0], 1e-10) << "relaxation " << relax;
        EXPECT_NEAR(coupled.state().v[0], ref.state().v[0], 1e-9) << "relaxation " << relax;
    }
}

TEST(RigidBodyMotion, RestoreRollsTheStepBack) {
    RigidBodyMotion m(heave_body(), std::make_unique<RungeKutta4>(), {0.7, 3});
    State s0 = m.tree().reference_state();
    s0.v[0] = 1.0;
    m.initialise(s0);
    m.predict(0.1);
    m.set_fluid_wrench(0, {Vec3(0, 0, 5.0), Vec3::Zero()});
    m.correct();
    const State after_first = m.state();
    m.restore();
    EXPECT_EQ(m.state().q, s0.q);
    EXPECT_EQ(m.state().v, s0.v);
    // Redoing the step with the same wrench gives the same state.
    m.predict(0.1);
    m.set_fluid_wrench(0, {Vec3(0, 0, 5.0), Vec3::Zero()});
    m.correct();
    EXPECT_EQ(m.state().q, after_first.q);
}

TEST(RigidBodyMotion, TowedHullReportsTheTowForce) {
    // Surge prescribed at 1.5 m/s, heave and pitch free: a resistance of 30 N at the centre of mass needs a
    // towing force of 30 N at constant speed.
    BodySpec hull;
    hull.name = "hull";
    hull.mass = {100.0, Vec3(0.2, 0, 0), Vec3(10, 80, 85).asDiagonal()};
    hull.joints = {"Px", "Pz", "Ry"};
    auto tree = BodyTree::from_specs({hull});
    tree.prescribe("hull", "Px", Prescribed::velocity, std::make_shared<ConstantFunction>(1.5));
    RigidBodyMotion m(std::move(tree), std::make_unique<Newmark>());
    m.initialise(m.tree().reference_state());
    m.predict(0.05);
    m.set_fluid_wrench(0, {Vec3(-30.0, 0, 0), Vec3::Zero()});
    m.correct();
    EXPECT_NEAR(m.joint_forces()[0], 30.0, 1e-10);
    EXPECT_NEAR(m.state().v[0], 1.5, 1e-14);
    EXPECT_NEAR(m.state().q[0], 0.075, 1e-14);
}

TEST(RigidBodyMotion, ResumeContinuesExactlyFromAWrittenStateAndWrench) {
    // The loosely coupled step of a flow solver: the wrench of the last step's flow, relaxed, then the step.
    auto run = [](RigidBodyMotion& m, int steps) {
        for (int n = 0; n < steps; ++n) {
            const Wrench w = flow_force(m.motion(0));
            m.predict(0.01);
            m.set_fluid_wrench(0, w);
            m.correct();
        }
    };
    RigidBodyMotion whole(heave_body(), std::make_unique<Newmark>(), {0.6, 1});
    State s0 = whole.tree().reference_state();
    s0.q[0] = 0.1;
    whole.initialise(s0);
    run(whole, 40);
    // Written at step 40: the state and the relaxed wrench in use.
    const State written = whole.state();
    const std::vector<Wrench> wrench{whole.fluid_wrench(0)};
    run(whole, 40);
    RigidBodyMotion resumed(heave_body(), std::make_unique<Newmark>(), {0.6, 1});
    resumed.resume(written, wrench);
    run(resumed, 40);
    EXPECT_EQ(resumed.state().q, whole.state().q);
    EXPECT_EQ(resumed.state().v, whole.state().v);
    EXPECT_EQ(resumed.state().a, whole.state().a);
    // initialise() instead recomputes the accelerations and takes the wrench unrelaxed: not the same run.
    RigidBodyMotion restarted(heave_body(), std::make_unique<Newmark>(), {0.6, 1});
    restarted.initialise(written);
    run(restarted, 40);
    EXPECT_NE(restarted.state().q, whole.state().q);
}
