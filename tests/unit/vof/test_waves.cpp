// Wave theories: dispersion against the table in ../shared/reference/waves.md, Stokes 2nd-order crests and
// troughs, continuity of the kinematics, the Doppler-shifted dispersion, the ramp, the breaking limit, and
// irregular seas that carry the spectrum's Hs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "froude/core/io/parser.hpp"
#include "froude/vof/waves/irregular_waves.hpp"
#include "froude/vof/waves/wave_models.hpp"
#include "froude/vof/waves/stokes_fifth.hpp"
#include "froude/vof/waves/stokes_waves.hpp"

using namespace froude;
using namespace froude::vof;

namespace {

constexpr scalar pi = std::numbers::pi;

WaveParameters regular(scalar H, scalar T, scalar h) {
    WaveParameters p;
    p.H = H;
    p.T = T;
    p.h = h;
    return p;
}

}  // namespace

TEST(Waves, DispersionMatchesTheReferenceTable) {
    // (H, T, h) -> k (1/m), L (m) of waves.md: the OpenFOAM stokesI/II/V tutorial waves, a deep-water check, T = 2 s at 1 m.
    const struct {
        scalar H, T, h, k, L;
    } rows[] = {{0.05, 3.0, 0.6, 0.90383, 6.9518}, {0.05, 3.0, 0.4, 1.08986, 5.7651}, {0.10, 2.0, 0.4, 1.70048, 3.6950},
                {1.0, 8.0, 1000.0, 0.06288, 99.9238}, {0.10, 2.0, 1.0, 1.20474, 5.2154}};
    for (const auto& r : rows) {
        const StokesWave w(regular(r.H, r.T, r.h), 1);
        EXPECT_NEAR(w.k(), r.k, 5e-5 * r.k) << "T " << r.T << " h " << r.h;
        EXPECT_NEAR(w.wavelength(), r.L, 5e-5 * r.L) << "T " << r.T << " h " << r.h;
    }
    // Deep water: L0 = g T^2 / (2 pi).
    const StokesWave deep(regular(1.0, 8.0, 1e4), 1);
    EXPECT_NEAR(deep.wavelength(), 9.81 * 64 / (2 * pi), 1e-9);
}

TEST(Waves, StokesSecondOrderCrestAndTrough) {
    // The stokesI tutorial wave at second order: crest 0.02821 m, trough -0.02179 m (waves.md).
    const StokesWave w(regular(0.05, 3.0, 0.6), 2);
    EXPECT_NEAR(w.elevation(0, 0, 0), 0.02821, 5e-6);
    EXPECT_NEAR(w.elevation(w.wavelength() / 2, 0, 0), -0.02179, 5e-6);
    const StokesWave w1(regular(0.05, 3.0, 0.6), 1);
    EXPECT_NEAR(w1.elevation(0, 0, 0), 0.025, 1e-15);
}

TEST(Waves, KinematicsAreDivergenceFreeAndMatchTheSurfaceMotion) {
    for (const int order : {1, 2}) {
        WaveParameters p = regular(0.05, 3.0, 0.6);
        p.beta = 0.3;
        const StokesWave w(p, order);
        const scalar d = 1e-5, t = 0.7;
        for (const scalar z : {-0.5, -0.2, -0.03}) {
            const Vec3 x{1.3, 0.4, z};
            const auto U = [&](scalar dx, scalar dy, scalar dz) { return w.velocity({x[0] + dx, x[1] + dy, x[2] + dz}, t); };
            const scalar div = (U(d, 0, 0)[0] - U(-d, 0, 0)[0] + U(0, d, 0)[1] - U(0, -d, 0)[1] + U(0, 0, d)[2] - U(0, 0, -d)[2]) / (2 * d);
            EXPECT_NEAR(div, 0.0, 1e-7) << "order " << order << " z " << z;
        }
        // Linear theory: d(eta)/dt = w at z = 0 (the linearised kinematic condition), where the surface is up.
        if (order == 1) {
            const scalar eta_t = (w.elevation(0.5, 0, t + d) - w.elevation(0.5, 0, t - d)) / (2 * d);
            ASSERT_GT(w.elevation(0.5, 0, t), 0.0);   // the surface is up there, so z = 0 is in the water
            EXPECT_NEAR(w.velocity({0.5, 0, 0}, t)[2], eta_t, 1e-8);
        }
    }
}

TEST(Waves, CurrentShiftsTheDispersion) {
    WaveParameters p = regular(0.05, 3.0, 0.6);
    p.current = 0.4;
    const StokesWave w(p, 1);
    const scalar wr = w.omega() - w.k() * 0.4;
    EXPECT_NEAR(wr * wr, 9.81 * w.k() * std::tanh(w.k() * 0.6), 1e-10);
    EXPECT_GT(w.wavelength(), StokesWave(regular(0.05, 3.0, 0.6), 1).wavelength());   // a following current stretches the waves
    EXPECT_NEAR(w.velocity({0, 0, -0.3}, 1.0)[0] - StokesWave(regular(0.05, 3.0, 0.6), 1).velocity({0, 0, -0.3}, 1.0)[0], 0.4, 0.1);
}

TEST(Waves, RampGrowsTheWaveFromRest) {
    WaveParameters p = regular(0.05, 3.0, 0.6);
    p.ramp_time = 3.0;
    const StokesWave w(p, 1);
    EXPECT_EQ(w.elevation(0, 0, 0), 0.0);
    EXPECT_NEAR(mag(w.velocity({0, 0, -0.1}, 0.0)), 0.0, 1e-15);
    EXPECT_NEAR(w.elevation(0, 0, 6.0), 0.025, 1e-12);   // full height after the ramp, t = 2 T
    EXPECT_NEAR(w.ramp(1.5), 0.5, 1e-15);
}

TEST(Waves, BreakingLimitAndBadParameters) {
    const auto e = check_regular_wave(regular(0.6, 2.0, 0.4));   // H/L = 0.16
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->first, "waveHeight");
    EXPECT_NE(e->second.find("exceeds the breaking limit 0.142 tanh(k h)"), std::string::npos) << e->second;
    EXPECT_FALSE(check_regular_wave(regular(0.05, 3.0, 0.6)).has_value());
    EXPECT_EQ(check_regular_wave(regular(0.05, 3.0, 0.0))->first, "waterDepth");
    EXPECT_EQ(check_regular_wave(regular(0.05, 0.0, 0.6))->first, "wavePeriod");
}

TEST(Waves, IrregularSeaCarriesTheSpectrumsHs) {
    WaveParameters p = regular(0.08, 1.5, 1.0);
    SpectrumParameters s;
    const IrregularWaves sea(p, s);
    ASSERT_EQ(sea.components().size(), 100u);
    // Over the record's repeat period 2 pi / d_omega the components are orthogonal: var(eta) = m0 = (Hs/4)^2.
    const scalar wp = 2 * pi / p.T, dw = (s.omega_max - s.omega_min) * wp / s.n_components, Trep = 2 * pi / dw;
    const int n = 20000;
    scalar var = 0;
    for (int i = 0; i < n; ++i) {
        const scalar eta = sea.elevation(0.0, 0.0, Trep * i / n);
        var += eta * eta / n;
    }
    EXPECT_NEAR(4 * std::sqrt(var), p.H, 1e-6 * p.H);
    // The spectrum peaks at omega_p.
    scalar best = 0, w_best = 0;
    for (const auto& c : sea.components())
        if (sea.spectrum(c.omega) > best) best = sea.spectrum(c.omega), w_best = c.omega;
    EXPECT_NEAR(w_best, wp, dw);
    // The seed fixes the sea.
    EXPECT_EQ(IrregularWaves(p, s).elevation(1.0, 0.0, 3.0), sea.elevation(1.0, 0.0, 3.0));
    SpectrumParameters s2 = s;
    s2.seed = 2;
    EXPECT_NE(IrregularWaves(p, s2).elevation(1.0, 0.0, 3.0), sea.elevation(1.0, 0.0, 3.0));
}

TEST(Waves, StokesFifthMatchesFentonsFifthOrderSolution) {
    // Fenton's (1985) fifth-order theory as computed by the program of ChiaCheng-Tsai/FentonStokesClass
    // ("Solution(Stokes5).res", "Solution(Stokes).res"): h = 1, L/h = 8, H/h = 0.3 and 0.45; dimensionless period
    // T sqrt(g/h), surface harmonics E_j of k eta and potential harmonics B_j (non-dimensional with g and k).
    const struct {
        scalar H, T;
        std::array<scalar, 5> E, B;
    } cases[] = {{0.3, 8.5184, {1.1085623e-1, 2.7030818e-2, 6.3316832e-3, 2.1243859e-3, 6.2180771e-4},
                  {1.3411476e-1, 1.5378594e-2, 1.4247651e-3, 3.5681394e-5, -2.3287527e-5}},
                 {0.45, 8.2861, {1.5718425e-1, 4.7920523e-2, 1.4808480e-2, 1.0754704e-2, 4.7218523e-3},
                  {1.8676141e-1, 2.5616893e-2, 3.3736942e-3, 1.8063706e-4, -1.7683966e-4}}};
    const scalar g = 9.81, k_ref = 2 * pi / 8;
    for (const auto& c : cases) {
        WaveParameters p = regular(c.H, c.T / std::sqrt(g), 1.0);
        p.phase = 0;
        const StokesFifth w(p);
        EXPECT_NEAR(w.k(), k_ref, 2e-5 * k_ref) << c.H;   // the period has 5 digits
        for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(w.elevation_harmonics()[j], c.E[j], 2e-6) << c.H << " E" << j + 1;
        // The bed velocity: u = sqrt(g/k) sum_j j B_j cos(j theta) / cosh(j k h) (Fenton's potential).
        for (const scalar theta : {0.0, 0.7, 2.0, pi}) {
            scalar u = 0;
            for (std::size_t j = 0; j < 5; ++j) {
                const scalar n = static_cast<scalar>(j + 1);
                u += std::sqrt(g / k_ref) * n * c.B[j] * std::cos(n * theta) / std::cosh(n * k_ref);
            }
            const Vec3 v = w.velocity({theta / w.k(), 0, -1.0}, 0);
            EXPECT_NEAR(v[0], u, 2e-5 * std::sqrt(g / k_ref)) << c.H << " theta " << theta;
            EXPECT_NEAR(v[2], 0.0, 1e-12);
        }
    }
}

TEST(Waves, StokesFifthSatisfiesTheSurfaceConditionsToFifthOrder) {
    // In the frame moving with the wave the surface is a streamline: (u - c) d eta/dx = w there. The
    // residual of a fifth-order theory falls as eps^6: halving the height divides it by about 64.
    auto residual = [](scalar H) {
        WaveParameters p = regular(H, 2.0, 0.8);
        p.phase = 0;
        const StokesFifth w(p);
        const scalar c = w.celerity(), dx = 1e-6 * w.wavelength();
        scalar worst = 0;
        for (int i = 0; i < 64; ++i) {
            const scalar x = w.wavelength() * i / 64.0;
            const scalar eta = w.elevation(x, 0, 0);
            const scalar slope = (w.elevation(x + dx, 0, 0) - w.elevation(x - dx, 0, 0)) / (2 * dx);
            const Vec3 u = w.velocity({x, 0, eta}, 0);
            worst = std::max(worst, std::abs((u[0] - c) * slope - u[2]) / c);
        }
        return worst;
    };
    const scalar r1 = residual(0.08), r2 = residual(0.04);
    EXPECT_LT(r1, 1e-4);
    EXPECT_GT(r1 / r2, 40.0) << r1 << " " << r2;
}

TEST(Waves, WaveLengthGivesThePeriodAndMustAgreeWithIt) {
    // The stokesI tutorial's wave (T = 3 s in 0.6 m: L = 6.9518 m, waves.md).
    const Dict by_length = parse_dictionary("waveModel StokesI; waveHeight 0.05; waveLength 6.9518;", "constant/waveProperties");
    EXPECT_NEAR(make_wave_theory(by_length, 0.6, 9.81)->parameters().T, 3.0, 1e-4);
    const Dict both = parse_dictionary("waveModel StokesI; waveHeight 0.05; wavePeriod 3; waveLength 6.95;", "constant/waveProperties");
    EXPECT_NEAR(make_wave_theory(both, 0.6, 9.81)->parameters().T, 3.0, 1e-12);
    const Dict bad = parse_dictionary("waveModel StokesI; waveHeight 0.05; wavePeriod 3; waveLength 5;", "constant/waveProperties");
    std::string e;
    try {
        make_wave_theory(bad, 0.6, 9.81);
    } catch (const std::exception& x) {
        e = x.what();
    }
    EXPECT_NE(e.find("the dispersion relation gives L = 6.95"), std::string::npos) << e;
    EXPECT_NE(e.find("waveLength"), std::string::npos) << e;
}
