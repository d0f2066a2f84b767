#pragma once
// Prescribed rigid motion of a set of cells, as OpenFOAM's solidBodyMotionFunctions: the pose at
// time t maps a point's initial position x0 to  x = R x0 + c,  and every point moves with the
// rigid velocity  v(x) = dc/dt + omega x (x - c)  (omega the angular velocity, world frame).
//   linearMotion              velocity U:                      c = U t
//   rotatingMotion            origin o, axis a, omega(t):      R = rotation about a by int_0^t omega, c = o - R o
//   oscillatingLinearMotion   amplitude A, omega w:            c = A sin(w t)
//   oscillatingRotatingMotion origin o, amplitude (degrees about x, y, z), omega w: angles A sin(w t),
//                             R = R_z R_y R_x (about x first), c = o - R o
//   multiMotion               sub-dictionaries, each a motion, applied in order (the first innermost)
// A motion's parameters sit in `<type>Coeffs` (v1912) or beside `solidBodyMotionFunction`.
#include <memory>
#include <string>
#include <vector>

#include "froude/core/field/function1.hpp"
#include "froude/core/io/dictionary.hpp"
#include "froude/core/types.hpp"

namespace froude {

/// A rigid placement and its rate: x = R x0 + c, v(x) = c_dot + omega x (x - c).
struct RigidPose {
    Tensor R = identity_tensor();
    Vec3 c{};
    Vec3 omega{};
    Vec3 c_dot{};

    static Tensor identity_tensor();
    Vec3 place(const Vec3& x0) const;
    Vec3 velocity(const Vec3& x) const { return c_dot + cross(omega, x - c); }
    /// This pose after `inner` (x = this(inner(x0))), with velocities composed.
    RigidPose after(const RigidPose& inner) const;
};

/// R x (R row-major).
Vec3 rotate(const Tensor& R, const Vec3& x);
/// Rotation by `angle` (radians) about the unit vector `axis` (Rodrigues).
Tensor axis_rotation(const Vec3& axis, scalar angle);

class SolidBodyMotion {
public:
    virtual ~SolidBodyMotion() = default;
    virtual RigidPose pose(scalar t) const = 0;
};

/// A pose set from outside, the same for every t: the motion of a zone that follows a rigid body
/// (the ship coupling sets it from lib6dof's state before the mesh moves).
class SetPoseMotion final : public SolidBodyMotion {
public:
    void set(const RigidPose& p) { pose_ = p; }
    RigidPose pose(scalar /*t*/) const override { return pose_; }

private:
    RigidPose pose_;
};

/// The motion `solidBodyMotionFunction <type>;` of `dict` selects; an unknown type is an error
/// listing the available ones.
std::unique_ptr<SolidBodyMotion> make_solid_body_motion(const Dict& dict);
std::vector<std::string> solid_body_motion_types();

}  // namespace froude
