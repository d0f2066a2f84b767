#include "froude/sixdof/rigid_body_motion.hpp"

#include "froude/sixdof/model_error.hpp"

namespace froude::sixdof {

RigidBodyMotion::RigidBodyMotion(BodyTree tree, std::unique_ptr<Integrator> integrator, MotionControls controls)
    : tree_(std::move(tree)), integrator_(std::move(integrator)), controls_(controls), solver_(tree_) {
    if (!integrator_) throw ModelError("rigidBodyMotion", "solver", "an integrator is required");
    if (!(controls_.acceleration_relaxation > 0.0 && controls_.acceleration_relaxation <= 1.0))
        throw ModelError("rigidBodyMotion", "accelerationRelaxation", "must be in (0, 1]");
    if (controls_.n_sub_steps < 1) throw ModelError("rigidBodyMotion", "nSubSteps", "must be at least 1");
    used_.body.resize(tree_.n_bodies());
    state_ = old_ = tree_.reference_state();
}

LoadFunction RigidBodyMotion::loads() const {
    return [this](const State& s, const ArticulatedBodySolver& kin, Loads& l) {
        for (std::size_t b = 0; b < used_.body.size(); ++b) {
            l.on(static_cast<int>(b)).force += used_.body[b].force;
            l.on(static_cast<int>(b)).moment += used_.body[b].moment;
        }
        for (const auto& r : restraints_) r->add(kin, s, l);
        if (extra_) extra_(s, kin, l);
    };
}

void RigidBodyMotion::initialise(State s) {
    // The wrench last given applies unrelaxed at the start.
    for (std::size_t b = 0; b < used_.body.size() && b < fresh_.body.size(); ++b) used_.body[b] = fresh_.body[b];
    tree_.apply_prescriptions(s);
    Loads work;
    s.a = Integrator::evaluate(solver_, s, loads(), work);
    state_ = old_ = std::move(s);
}

void RigidBodyMotion::resume(State s, std::vector<Wrench> fluid) {
    if (static_cast<int>(fluid.size()) != tree_.n_bodies()) throw ModelError("rigidBodyMotion", "fluidWrenches", "one wrench per body");
    used_.body = std::move(fluid);
    fresh_ = used_;
    used_old_ = used_;
    state_ = old_ = std::move(s);
}

void RigidBodyMotion::advance() {
    state_ = old_;
    const double h = dt_ / controls_.n_sub_steps;
    const LoadFunction f = loads();
    for (int k = 0; k < controls_.n_sub_steps; ++k) integrator_->step(solver_, state_, h, f);
}

void RigidBodyMotion::predict(double dt) {
    if (!(dt > 0.0)) throw ModelError("rigidBodyMotion", "deltaT", "must be positive");
    dt_ = dt;
    old_ = state_;
    used_old_ = used_;
    fresh_ = used_;
    advance();
}

void RigidBodyMotion::set_fluid_wrench(int b, const Wrench& w) {
    if (b < 0 || b >= tree_.n_bodies()) throw ModelError("rigidBodyMotion", "body", "index out of range");
    fresh_.on(b) = w;
}

void RigidBodyMotion::correct() {
    const double r = controls_.acceleration_relaxation;
    for (std::size_t b = 0; b < used_.body.size(); ++b) {
        const Wrench& n = fresh_.body.size() > b ? fresh_.body[b] : Wrench{};
        used_.body[b].force = r * n.force + (1.0 - r) * used_.body[b].force;
        used_.body[b].moment = r * n.moment + (1.0 - r) * used_.body[b].moment;
    }
    advance();
}

void RigidBodyMotion::restore() {
    state_ = old_;
    used_ = used_old_;
}

BodyMotion RigidBodyMotion::motion(int b) {
    solver_.kinematics(state_);
    return solver_.motion(b);
}

Eigen::VectorXd RigidBodyMotion::joint_forces() {
    Loads work;
    (void)Integrator::evaluate(solver_, state_, loads(), work);
    return solver_.joint_forces();
}

}  // namespace froude::sixdof
