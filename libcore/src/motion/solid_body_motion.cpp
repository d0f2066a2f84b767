#include "froude/core/motion/solid_body_motion.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <numbers>

#include "froude/core/util/error.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

namespace {

Tensor multiply(const Tensor& A, const Tensor& B) {
    Tensor r;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            for (std::size_t k = 0; k < 3; ++k) r.c[3 * i + j] += A.c[3 * i + k] * B.c[3 * k + j];
    return r;
}

/// A pose rotating by R about `origin` with angular velocity omega: c = o - R o, c_dot = -omega x (R o).
RigidPose rotation_about(const Vec3& origin, const Tensor& R, const Vec3& omega) {
    RigidPose p;
    p.R = R;
    const Vec3 Ro = rotate(R, origin);
    p.c = origin - Ro;
    p.omega = omega;
    p.c_dot = -1.0 * cross(omega, Ro);
    return p;
}

/// The parameters: `<type>Coeffs` if present (v1912's layout), else the dictionary itself.
const Dict& coefficients(const Dict& d, const std::string& type) {
    const Dict* c = d.sub_or_null(type + "Coeffs");
    return c ? *c : d;
}

Vec3 unit(const Entry& e) {
    const Vec3 a = e.get<Vec3>();
    const scalar m = mag(a);
    if (!(m > 0)) e.fail("the rotation axis must not be zero", "a vector, e.g. (0 0 1)");
    return a / m;
}

class LinearMotion final : public SolidBodyMotion {
public:
    explicit LinearMotion(const Dict& d) : U_(d.get<Vec3>("velocity")) {}
    RigidPose pose(scalar t) const override {
        RigidPose p;
        p.c = U_ * t;
        p.c_dot = U_;
        return p;
    }

private:
    Vec3 U_;
};

class RotatingMotion final : public SolidBodyMotion {
public:
    explicit RotatingMotion(const Dict& d)
        : origin_(d.get<Vec3>("origin")), axis_(unit(d.at("axis"))), omega_(read_function1<scalar>(d, "omega")) {}
    RigidPose pose(scalar t) const override {
        return rotation_about(origin_, axis_rotation(axis_, angle(t)), omega_->value(t) * axis_);
    }

private:
    /// int_0^t omega: composite Simpson (exact for a constant, a linear or a quadratic rate).
    scalar angle(scalar t) const {
        constexpr int n = 512;
        const scalar h = t / n;
        scalar s = omega_->value(0) + omega_->value(t);
        for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * omega_->value(i * h);
        return s * h / 3.0;
    }
    Vec3 origin_, axis_;
    std::unique_ptr<Function1<scalar>> omega_;
};

class OscillatingLinearMotion final : public SolidBodyMotion {
public:
    explicit OscillatingLinearMotion(const Dict& d) : A_(d.get<Vec3>("amplitude")), w_(d.get<scalar>("omega")) {}
    RigidPose pose(scalar t) const override {
        RigidPose p;
        p.c = std::sin(w_ * t) * A_;
        p.c_dot = w_ * std::cos(w_ * t) * A_;
        return p;
    }

private:
    Vec3 A_;
    scalar w_;
};

class OscillatingRotatingMotion final : public SolidBodyMotion {
public:
    explicit OscillatingRotatingMotion(const Dict& d)
        : origin_(d.get<Vec3>("origin")), A_(d.get<Vec3>("amplitude") * (std::numbers::pi / 180.0)), w_(d.get<scalar>("omega")) {}
    RigidPose pose(scalar t) const override {
        const Vec3 a = std::sin(w_ * t) * A_, rate = w_ * std::cos(w_ * t) * A_;
        const Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
        const Tensor Rz = axis_rotation(ez, a[2]), Ry = axis_rotation(ey, a[1]), Rx = axis_rotation(ex, a[0]);
        const Tensor Rzy = multiply(Rz, Ry);
        // omega = gamma' e_z + beta' R_z e_y + alpha' R_z R_y e_x.
        const Vec3 omega = rate[2] * ez + rate[1] * rotate(Rz, ey) + rate[0] * rotate(Rzy, ex);
        return rotation_about(origin_, multiply(Rzy, Rx), omega);
    }

private:
    Vec3 origin_, A_;
    scalar w_;
};

/// OpenFOAM's SDA ("ship design analysis"): a tank rolling about x through CofG, swaying in y and
/// heaving in z with a roll period drifting linearly in time, Tp_i = Tp + dTp t/dTi, and a roll
/// amplitude peaking where Tp_i meets the ship's natural period Tpn:
///     roll  = A sin(w t + ph),   A = max(rollAmax exp(-(Tp_i - Tpn)^2/(2 Q)), rollAmin),   w = 2 pi/Tp_i,
///     ph    = 2 pi ((Tp/u - 1) + ln u - ln Tp)/r,   r = dTp/dTi,  u = Tp + r t,
///     sway  = swayA (sin(w t + ph + pi) - sin(ph + pi)),  heave = heaveA (sin(w t + ph + pi/2) - sin(ph + pi/2)),
/// the points placed at CofG + (0, sway, heave) + R_x(roll)(x0 - CofG) (as OpenFOAM v1912 moves them,
/// checked on its sloshingTank2D). With lamda > 1 the full-scale amplitudes and periods given are
/// scaled down: lengths by lamda, times by sqrt(lamda). Velocities by central differences.
class SdaMotion final : public SolidBodyMotion {
public:
    explicit SdaMotion(const Dict& d)
        : cofg_(d.get<Vec3>("CofG")), roll_max_(d.get<scalar>("rollAmax")), roll_min_(d.get<scalar>("rollAmin")), heave_(d.get<scalar>("heaveA")),
          sway_(d.get<scalar>("swayA")), q_(d.get<scalar>("Q")), tp_(d.get<scalar>("Tp")), tpn_(d.get<scalar>("Tpn")), dti_(d.get<scalar>("dTi")),
          dtp_(d.get<scalar>("dTp")) {
        const scalar lamda = d.get<scalar>("lamda");
        if (!(lamda > 0)) d.at("lamda").fail("the model scale must be positive", "lamda 50; (1: full scale)");
        if (!(q_ > 0)) d.at("Q").fail("must be positive", "Q 2;");
        if (dti_ == 0) d.at("dTi").fail("must not be zero", "dTi 0.059;");
        if (dtp_ == 0) d.at("dTp").fail("must not be zero (the phase formula divides by dTp/dTi)", "dTp -0.001;");
        if (lamda > 1 + 1e-15) {
            const scalar s = std::sqrt(lamda);
            heave_ /= lamda;
            sway_ /= lamda;
            tp_ /= s;
            tpn_ /= s;
            dti_ /= s;
            dtp_ /= s;
        }
    }
    RigidPose pose(scalar t) const override {
        const auto [roll, T] = motion(t);
        constexpr scalar h = 1e-6;
        const auto [roll_p, T_p] = motion(t + h);
        const auto [roll_m, T_m] = motion(t - h);
        const Vec3 ex{1, 0, 0};
        RigidPose p = rotation_about(cofg_, axis_rotation(ex, roll), (roll_p - roll_m) / (2 * h) * ex);
        p.c += T;
        p.c_dot += (T_p - T_m) / (2 * h);
        return p;
    }

private:
    std::pair<scalar, Vec3> motion(scalar t) const {
        const scalar pi = std::numbers::pi;
        const scalar tpi = tp_ + dtp_ * (t / dti_), w = 2 * pi / tpi;
        const scalar r = dtp_ / dti_, u = tp_ + r * t;
        const scalar ph = 2 * pi * ((tp_ / u - 1) + std::log(std::abs(u)) - std::log(tp_)) / r;
        const scalar amplitude = std::max(roll_max_ * std::exp(-(tpi - tpn_) * (tpi - tpn_) / (2 * q_)), roll_min_);
        const Vec3 T{0, sway_ * (std::sin(w * t + ph + pi) - std::sin(ph + pi)), heave_ * (std::sin(w * t + ph + pi / 2) - std::sin(ph + pi / 2))};
        return {amplitude * std::sin(w * t + ph), T};
    }
    Vec3 cofg_;
    scalar roll_max_, roll_min_, heave_, sway_, q_, tp_, tpn_, dti_, dtp_;
};

using MotionRegistry = Registry<SolidBodyMotion, const Dict&>;

class MultiMotion final : public SolidBodyMotion {
public:
    explicit MultiMotion(const Dict& d) {
        for (std::size_t i = 0; i < d.size(); ++i) {
            const Entry& e = d.entry(i);
            if (e.is_dict()) parts_.push_back(make_solid_body_motion(e.dict()));
        }
        if (parts_.empty()) d.fail("multiMotion lists no motions", "sub-dictionaries, each with a solidBodyMotionFunction");
    }
    RigidPose pose(scalar t) const override {
        RigidPose p = parts_.front()->pose(t);
        for (std::size_t i = 1; i < parts_.size(); ++i) p = parts_[i]->pose(t).after(p);
        return p;
    }

private:
    std::vector<std::unique_ptr<SolidBodyMotion>> parts_;
};

template <class M>
MotionRegistry::Factory factory() {
    return [](const Dict& d) -> std::unique_ptr<SolidBodyMotion> { return std::make_unique<M>(d); };
}

const MotionRegistry& registry() {
    static const MotionRegistry r = [] {
        MotionRegistry m("solid-body motion function");
        m.add("linearMotion", factory<LinearMotion>(),
              ParamSchema("linearMotion", "translation at constant velocity").required("velocity", ParamKind::vector3, "velocity", "m/s"));
        m.add("rotatingMotion", factory<RotatingMotion>(),
              ParamSchema("rotatingMotion", "rotation about an axis at a rate omega(t)")
                  .required("origin", ParamKind::vector3, "a point on the axis", "m")
                  .required("axis", ParamKind::vector3, "axis direction")
                  .required("omega", ParamKind::function1, "rotation rate", "rad/s"));
        m.add("oscillatingLinearMotion", factory<OscillatingLinearMotion>(),
              ParamSchema("oscillatingLinearMotion", "displacement amplitude sin(omega t)")
                  .required("amplitude", ParamKind::vector3, "displacement amplitude", "m")
                  .required("omega", ParamKind::number, "circular frequency", "rad/s"));
        m.add("oscillatingRotatingMotion", factory<OscillatingRotatingMotion>(),
              ParamSchema("oscillatingRotatingMotion", "rotation by angles amplitude sin(omega t) about x, y and z")
                  .required("origin", ParamKind::vector3, "centre of rotation", "m")
                  .required("amplitude", ParamKind::vector3, "angle amplitudes about x, y, z", "degrees")
                  .required("omega", ParamKind::number, "circular frequency", "rad/s"));
        m.add("SDA", factory<SdaMotion>(),
              ParamSchema("SDA", "ship-design-analysis roll, sway and heave of a tank (OpenFOAM's sloshing tutorials)")
                  .required("CofG", ParamKind::vector3, "centre of the roll", "m")
                  .required("lamda", ParamKind::number, "model scale (lengths / lamda, times / sqrt(lamda))")
                  .required("rollAmax", ParamKind::number, "largest roll amplitude", "rad")
                  .required("rollAmin", ParamKind::number, "smallest roll amplitude", "rad")
                  .required("heaveA", ParamKind::number, "heave amplitude (full scale)", "m")
                  .required("swayA", ParamKind::number, "sway amplitude (full scale)", "m")
                  .required("Q", ParamKind::number, "width of the roll amplitude's peak", "s^2")
                  .required("Tp", ParamKind::number, "roll period at t = 0 (full scale)", "s")
                  .required("Tpn", ParamKind::number, "the ship's natural roll period (full scale)", "s")
                  .required("dTi", ParamKind::number, "time over which the period changes by dTp (full scale)", "s")
                  .required("dTp", ParamKind::number, "change of the period per dTi (full scale)", "s"));
        m.add("multiMotion", factory<MultiMotion>(), ParamSchema("multiMotion", "motions applied in order, each a sub-dictionary"));
        return m;
    }();
    return r;
}

}  // namespace

Tensor RigidPose::identity_tensor() {
    Tensor I;
    I.c[0] = I.c[4] = I.c[8] = 1.0;
    return I;
}

Vec3 RigidPose::place(const Vec3& x0) const { return rotate(R, x0) + c; }

RigidPose RigidPose::after(const RigidPose& inner) const {
    // x = R2 (R1 x0 + c1) + c2; omega = omega2 + R2 omega1; c_dot = c2' + R2 c1' + omega2 x (R2 c1).
    RigidPose p;
    p.R = multiply(R, inner.R);
    const Vec3 R2c1 = rotate(R, inner.c);
    p.c = R2c1 + c;
    p.omega = omega + rotate(R, inner.omega);
    p.c_dot = c_dot + rotate(R, inner.c_dot) + cross(omega, R2c1);
    return p;
}

Vec3 rotate(const Tensor& R, const Vec3& x) {
    return {R.c[0] * x[0] + R.c[1] * x[1] + R.c[2] * x[2], R.c[3] * x[0] + R.c[4] * x[1] + R.c[5] * x[2],
            R.c[6] * x[0] + R.c[7] * x[1] + R.c[8] * x[2]};
}

Tensor axis_rotation(const Vec3& a, scalar angle) {
    const scalar cs = std::cos(angle), sn = std::sin(angle), v = 1.0 - cs;
    Tensor R;
    R.c = {cs + a[0] * a[0] * v,        a[0] * a[1] * v - a[2] * sn, a[0] * a[2] * v + a[1] * sn,
           a[1] * a[0] * v + a[2] * sn, cs + a[1] * a[1] * v,        a[1] * a[2] * v - a[0] * sn,
           a[2] * a[0] * v - a[1] * sn, a[2] * a[1] * v + a[0] * sn, cs + a[2] * a[2] * v};
    return R;
}

std::unique_ptr<SolidBodyMotion> make_solid_body_motion(const Dict& dict) {
    const Entry& type_entry = dict.at("solidBodyMotionFunction");
    const std::string type = type_entry.get<std::string>();
    return registry().create(type, type_entry, coefficients(dict, type));  // an unknown type: the error lists the choices
}

std::vector<std::string> solid_body_motion_types() { return registry().names(); }

}  // namespace froude
