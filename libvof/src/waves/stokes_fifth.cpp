#include "froude/vof/waves/stokes_fifth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace froude::vof {

namespace {

/// Fenton's (1985) Table 1 coefficients for kh, S = sech(2 kh).
struct FentonCoefficients {
    scalar A11, A22, A31, A33, A42, A44, A51, A53, A55;
    scalar B22, B31, B42, B44, B53, B55;
    scalar C0, C2, C4;

    explicit FentonCoefficients(scalar kh) {
        const scalar S = 1 / std::cosh(2 * kh), sh = std::sinh(kh), th = std::tanh(kh);
        const scalar m = 1 - S;   // (1 - S) appears to powers 2 to 6
        auto p = [](scalar x, int n) { return std::pow(x, n); };
        A11 = 1 / sh;
        A22 = 3 * S * S / (2 * m * m);
        A31 = (-4 - 20 * S + 10 * S * S - 13 * p(S, 3)) / (8 * sh * p(m, 3));
        A33 = (-2 * S * S + 11 * p(S, 3)) / (8 * sh * p(m, 3));
        A42 = (12 * S - 14 * S * S - 264 * p(S, 3) - 45 * p(S, 4) - 13 * p(S, 5)) / (24 * p(m, 5));
        A44 = (10 * p(S, 3) - 174 * p(S, 4) + 291 * p(S, 5) + 278 * p(S, 6)) / (48 * (3 + 2 * S) * p(m, 5));
        const scalar d5 = sh * (3 + 2 * S) * p(m, 6);
        A51 = (-1184 + 32 * S + 13232 * S * S + 21712 * p(S, 3) + 20940 * p(S, 4) + 12554 * p(S, 5) - 500 * p(S, 6) -
               3341 * p(S, 7) - 670 * p(S, 8)) / (64 * d5 * (4 + S));
        A53 = (4 * S + 105 * S * S + 198 * p(S, 3) - 1376 * p(S, 4) - 1302 * p(S, 5) - 117 * p(S, 6) + 58 * p(S, 7)) / (32 * d5);
        A55 = (-6 * p(S, 3) + 272 * p(S, 4) - 1552 * p(S, 5) + 852 * p(S, 6) + 2029 * p(S, 7) + 430 * p(S, 8)) / (64 * d5 * (4 + S));
        B22 = (1 + 2 * S) / (2 * m) / th;
        B31 = -3 * (1 + 3 * S + 3 * S * S + 2 * p(S, 3)) / (8 * p(m, 3));
        B42 = (6 - 26 * S - 182 * S * S - 204 * p(S, 3) - 25 * p(S, 4) + 26 * p(S, 5)) / (6 * (3 + 2 * S) * p(m, 4)) / th;
        B44 = (24 + 92 * S + 122 * S * S + 66 * p(S, 3) + 67 * p(S, 4) + 34 * p(S, 5)) / (24 * (3 + 2 * S) * p(m, 4)) / th;
        const scalar e5 = (3 + 2 * S) * (4 + S) * p(m, 6);
        B53 = 9 * (132 + 17 * S - 2216 * S * S - 5897 * p(S, 3) - 6292 * p(S, 4) - 2687 * p(S, 5) + 194 * p(S, 6) + 467 * p(S, 7) +
                   82 * p(S, 8)) / (128 * e5);
        B55 = 5 * (300 + 1579 * S + 3176 * S * S + 2949 * p(S, 3) + 1188 * p(S, 4) + 675 * p(S, 5) + 1326 * p(S, 6) + 827 * p(S, 7) +
                   130 * p(S, 8)) / (384 * e5);
        C0 = std::sqrt(th);
        C2 = C0 * (2 + 7 * S * S) / (4 * m * m);
        C4 = C0 * (4 + 32 * S - 116 * S * S - 400 * p(S, 3) - 71 * p(S, 4) + 146 * p(S, 5)) / (32 * p(m, 5));
    }
    /// sqrt(k/g) times the wave speed relative to the current.
    scalar speed(scalar eps) const { return C0 + eps * eps * C2 + std::pow(eps, 4) * C4; }
};

}  // namespace

scalar stokes_fifth_wave_number(scalar omega, scalar H, scalar h, scalar g, scalar current) {
    auto f = [&](scalar k) { return k * current + std::sqrt(g * k) * FentonCoefficients(k * h).speed(0.5 * k * H) - omega; };
    scalar k = wave_number(omega, h, g, current);   // the linear solution
    for (int it = 0; it < 100; ++it) {
        const scalar dk = 1e-7 * k;
        const scalar fk = f(k), df = (f(k + dk) - f(k - dk)) / (2 * dk);
        const scalar step = fk / df;
        k = std::max(k - step, 0.5 * k);
        if (std::abs(step) < 1e-14 * k) break;
    }
    return k;
}

StokesFifth::StokesFifth(const WaveParameters& p) : WaveTheory(p) {
    omega_ = 2 * std::numbers::pi / p.T;
    k_ = stokes_fifth_wave_number(omega_, p.H, p.h, p.g, p.current);
    eps_ = 0.5 * k_ * p.H;
    const FentonCoefficients c(k_ * p.h);
    const scalar e = eps_, e2 = e * e, e3 = e2 * e, e4 = e3 * e, e5 = e4 * e;
    e_ = {e + e3 * c.B31 - e5 * (c.B53 + c.B55), e2 * c.B22 + e4 * c.B42, -e3 * c.B31 + e5 * c.B53, e4 * c.B44, e5 * c.B55};
    // j A_ij summed over the orders i of each harmonic j.
    a_ = {e * c.A11 + e3 * c.A31 + e5 * c.A51, 2 * (e2 * c.A22 + e4 * c.A42), 3 * (e3 * c.A33 + e5 * c.A53), 4 * e4 * c.A44,
          5 * e5 * c.A55};
    c0_ = c.C0;
}

scalar StokesFifth::wavelength() const { return 2 * std::numbers::pi / k_; }

scalar StokesFifth::celerity() const { return std::sqrt(p_.g / k_) * FentonCoefficients(k_ * p_.h).speed(eps_); }

scalar StokesFifth::elevation(scalar x, scalar y, scalar t) const {
    const scalar theta = k_ * along(x, y) - omega_ * t + p_.phase;
    scalar s = 0;
    for (int j = 0; j < 5; ++j) s += e_[static_cast<std::size_t>(j)] * std::cos((j + 1) * theta);
    return ramp(t) * s / k_;
}

Vec3 StokesFifth::velocity(const Vec3& pt, scalar t) const {
    const scalar theta = k_ * along(pt[0], pt[1]) - omega_ * t + p_.phase;
    // Kinematics below the surface; above it, those at the surface.
    const scalar z = std::min(pt[2], elevation(pt[0], pt[1], t));
    const scalar y = std::max(z + p_.h, 0.0);
    const scalar scale = c0_ * std::sqrt(p_.g / k_);
    scalar u = 0, w = 0;
    for (int j = 1; j <= 5; ++j) {
        const scalar a = a_[static_cast<std::size_t>(j - 1)];
        u += a * std::cosh(j * k_ * y) * std::cos(j * theta);
        w += a * std::sinh(j * k_ * y) * std::sin(j * theta);
    }
    const scalar r = ramp(t);
    return to_global(r * scale * u + p_.current, r * scale * w);
}

}  // namespace froude::vof
