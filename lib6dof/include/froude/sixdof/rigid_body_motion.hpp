#pragma once
// Strong coupling of the body tree with a flow solver, inside the PIMPLE outer correctors:
//     motion.predict(dt);                       // new pose from the last step's fluid wrench
//     for (outer ...) {
//         ... move the mesh to motion.motion(b), solve the flow, integrate the patch forces ...
//         motion.set_fluid_wrench(b, {F, M});
//         motion.correct();                     // redo the step from its start with the relaxed wrench
//     }
// The step always restarts from the state at the start of the time step (a copy), so sub-iterations and
// rollbacks (restore()) are exact. The fluid wrench is relaxed, W = r W_new + (1 - r) W_prev, which at a fixed
// pose is the same as relaxing the accelerations (OpenFOAM's accelerationRelaxation), since the accelerations
// are affine in the applied wrench. Restraints and extra loads (propeller thrust from a controller) are
// evaluated at every stage of the integrator.
#include <memory>
#include <vector>

#include "froude/sixdof/integrator.hpp"
#include "froude/sixdof/restraint.hpp"

namespace froude::sixdof {

struct MotionControls {
    double acceleration_relaxation = 1.0;   // (0, 1]
    int n_sub_steps = 1;                    // integrator steps per flow time step
};

class RigidBodyMotion {
public:
    RigidBodyMotion(BodyTree tree, std::unique_ptr<Integrator> integrator, MotionControls controls = {});

    void add_restraint(std::unique_ptr<Restraint> r) { restraints_.push_back(std::move(r)); }
    /// Loads added at every evaluation besides the fluid wrench and the restraints (e.g. a propeller model).
    void set_extra_loads(LoadFunction f) { extra_ = std::move(f); }

    /// Start from s, with the fluid wrench last given (unrelaxed) and accelerations consistent with it.
    void initialise(State s);
    /// Continue exactly from a written state (a restart): s as it was, accelerations included, and the
    /// relaxed fluid wrench per body that was in use (fluid_wrench() of each body when it was written).
    void resume(State s, std::vector<Wrench> fluid);
    /// Begin a time step of length dt from the current state, with the fluid wrench of the last step.
    void predict(double dt);
    /// The flow's wrench on body b (world frame, moment about its centre of mass) at the current pose; after
    /// predict(), before correct().
    void set_fluid_wrench(int b, const Wrench& w);
    /// Redo the current step from its start with the relaxed fluid wrench.
    void correct();
    /// Back to the start of the current step (state and fluid wrench), e.g. to redo it with a smaller dt.
    void restore();

    const State& state() const { return state_; }
    const State& old_state() const { return old_; }
    const BodyTree& tree() const { return tree_; }
    /// For changing prescriptions between steps (fix, prescribe, release).
    BodyTree& tree() { return tree_; }
    BodyMotion motion(int b);
    /// Generalised forces at every DOF at the current state (constraint forces of fixed/prescribed DOFs:
    /// the towing force of a towed hull).
    Eigen::VectorXd joint_forces();
    const Wrench& fluid_wrench(int b) const { return used_.body.at(b); }

private:
    void advance();
    LoadFunction loads() const;

    BodyTree tree_;
    std::unique_ptr<Integrator> integrator_;
    MotionControls controls_;
    ArticulatedBodySolver solver_;
    std::vector<std::unique_ptr<Restraint>> restraints_;
    LoadFunction extra_;
    State state_, old_;
    double dt_ = 0.0;
    Loads used_, used_old_, fresh_;   // relaxed wrench in use, at the step start, and the newest from the flow
};

}  // namespace froude::sixdof
