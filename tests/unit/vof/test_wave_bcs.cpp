// waveVelocity / waveAlpha: depth measured from the water against the patch, the wetted fractions and
// velocities of the theory, active absorption and the shallowWaterAbsorption outlet, errors at their entry.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/util/error.hpp"
#include "froude/vof/bc/register_vof_bcs.hpp"
#include "froude/vof/bc/wave_velocity.hpp"
#include "froude/vof/waves/stokes_waves.hpp"

using namespace froude;

namespace {

/// A 2-D tank 2 m long, 0.75 m high (z up), 40 x 15 cells: inlet at x = 0, outlet at x = 2.
PolyMesh tank() {
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (2 0 0) (2 0.04 0) (0 0.04 0) (0 0 0.75) (2 0 0.75) (2 0.04 0.75) (0 0.04 0.75));
blocks ( hex (0 1 2 3 4 5 6 7) (40 1 15) simpleGrading (1 1 1) );
boundary (
    inlet { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    ground { type wall; faces ((0 3 2 1)); }
    top { type patch; faces ((4 5 6 7)); }
    sides { type empty; faces ((0 1 5 4) (3 7 6 2)); }
);
)", "blockMeshDict"));
}

struct Tank {
    PolyMesh mesh = tank();
    Vec3 g{0, 0, -9.81};
    Dict wave_properties;
    VolField<scalar> alpha;
    Tank(const std::string& props, scalar level)
        : wave_properties(parse_dictionary(props, "constant/waveProperties")), alpha(make_alpha(mesh, level)) {}
    static VolField<scalar> make_alpha(const PolyMesh& m, scalar level) {
        std::vector<scalar> a(static_cast<std::size_t>(m.n_cells()));
        for (std::size_t c = 0; c < a.size(); ++c) a[c] = m.cell_centres()[c][2] < level ? 1.0 : 0.0;
        BcRegistries r;
        register_bcs(r);
        VolField<scalar>::Boundary bcs;
        static const Dict zg = parse_dictionary("type zeroGradient;", "0/alpha.water");
        static const Dict em = parse_dictionary("type empty;", "0/alpha.water");
        for (std::size_t p = 0; p < m.patches().size(); ++p) {
            const Dict& d = m.patches()[p].type == "empty" ? em : zg;
            bcs.push_back(r.scalar_bcs.create(d.get<std::string>("type"), d.at("type"), m, static_cast<label>(p), d, std::span<const scalar>(a)));
        }
        return VolField<scalar>("alpha.water", m, {}, std::move(a), std::move(bcs));
    }
    BcContext context(double t) const {
        BcContext ctx;
        ctx.time = t;
        ctx.g = &g;
        ctx.scalar_field = [this](const std::string& n) -> const VolField<scalar>* { return n == "alpha.water" ? &alpha : nullptr; };
        ctx.case_dict = [this](const std::string&) -> const Dict& { return wave_properties; };
        return ctx;
    }
};

const char* stokes = R"(
inlet { alpha alpha.water; waveModel StokesI; nPaddle 1; waveHeight 0.05; waveAngle 0; rampTime 3; activeAbsorption no; wavePeriod 3; }
outlet { alpha alpha.water; waveModel shallowWaterAbsorption; nPaddle 1; }
)";

const Dict& value_dict() {
    static const Dict d = parse_dictionary("type waveVelocity; value uniform (0 0 0);", "0/U");
    return d;
}

}  // namespace

TEST(WaveBoundaryConditions, StokesInletGivesTheTheorysLevelAndVelocity) {
    Tank s(stokes, 0.6);
    const label inlet = s.mesh.find_patch("inlet");
    const std::vector<Vec3> Uc(static_cast<std::size_t>(s.mesh.n_cells()));
    const std::vector<scalar> ac(Uc.size());
    WaveVelocity U(s.mesh, inlet, value_dict(), Uc);
    WaveAlpha alpha(s.mesh, inlet, parse_dictionary("type waveAlpha; value uniform 0;", "0/alpha.water"), ac);
    const double t = 4.2;   // after the ramp
    U.evaluate(Uc, s.context(t));
    alpha.evaluate(ac, s.context(t));
    EXPECT_NEAR(U.restart_state().at(0), 0.6, 1e-12);   // the measured still-water depth
    // The theory's wave at the paddle (x = 0), OpenFOAM's phase 1.5 pi.
    vof::WaveParameters p;
    p.H = 0.05, p.T = 3, p.h = 0.6, p.phase = 1.5 * std::numbers::pi;
    const vof::StokesWave w(p, 1);
    const scalar eta = w.elevation(0, 0, t);
    // The wetted fractions add up to the level: sum(alpha dz) = h + eta (faces 0.05 m high).
    scalar level = 0;
    for (const scalar a : alpha.values()) level += a * 0.05;
    EXPECT_NEAR(level, 0.6 + eta, 1e-12);
    // A fully wet face: the theory's velocity at its centre.
    const auto& faces = s.mesh.patches()[static_cast<std::size_t>(inlet)];
    for (std::size_t i = 0; i < U.size(); ++i) {
        const scalar z = s.mesh.face_centres()[static_cast<std::size_t>(faces.start) + i][2];
        if (z < 0.5) {
            const Vec3 u = w.velocity({0, 0, z - 0.6}, t);
            EXPECT_NEAR(U.values()[i][0], u[0], 1e-14) << z;
            EXPECT_NEAR(U.values()[i][2], u[2], 1e-14) << z;
        }
        if (z > 0.7) {
            EXPECT_EQ(alpha.values()[i], 0.0);
            EXPECT_EQ(mag(U.values()[i]), 0.0);
        }
    }
}

TEST(WaveBoundaryConditions, ShallowWaterAbsorptionDrainsARaisedLevel) {
    // Water 0.05 m above the still level of 0.6 m stands against the outlet: it flows out at
    // 0.05 sqrt(g / 0.65) on the wetted faces. The still level comes from waterDepth here.
    Tank s(std::string(stokes).replace(std::string(stokes).find("nPaddle 1; }\n"), 12, "nPaddle 1; waterDepth 0.6; }\n"), 0.65);
    const label outlet = s.mesh.find_patch("outlet");
    const std::vector<Vec3> Uc(static_cast<std::size_t>(s.mesh.n_cells()));
    WaveVelocity U(s.mesh, outlet, value_dict(), Uc);
    U.evaluate(Uc, s.context(1.0));
    const scalar expected = 0.05 * std::sqrt(9.81 / 0.65);
    const auto& faces = s.mesh.patches()[static_cast<std::size_t>(outlet)];
    for (std::size_t i = 0; i < U.size(); ++i) {
        const scalar zlo = s.mesh.face_centres()[static_cast<std::size_t>(faces.start) + i][2] - 0.025;
        EXPECT_NEAR(U.values()[i][0], zlo < 0.65 ? expected : 0.0, 1e-12) << zlo;
        EXPECT_NEAR(U.values()[i][2], 0.0, 1e-15);
    }
}

TEST(WaveBoundaryConditions, ActiveAbsorptionCorrectsTowardsTheTarget) {
    Tank s(std::string(stokes).replace(std::string(stokes).find("activeAbsorption no"), 19, "activeAbsorption yes"), 0.6);
    const label inlet = s.mesh.find_patch("inlet");
    const std::vector<Vec3> Uc(static_cast<std::size_t>(s.mesh.n_cells()));
    WaveVelocity U(s.mesh, inlet, value_dict(), Uc);
    WaveVelocity plain(s.mesh, inlet, value_dict(), Uc);
    Tank q(stokes, 0.6);
    U.evaluate(Uc, s.context(4.2));
    plain.evaluate(Uc, q.context(4.2));
    vof::WaveParameters p;
    p.H = 0.05, p.T = 3, p.h = 0.6, p.phase = 1.5 * std::numbers::pi;
    const scalar eta = vof::StokesWave(p, 1).elevation(0, 0, 4.2);
    // The cells hold still water (level 0.6): the correction is eta sqrt(g / 0.6) below that level.
    for (std::size_t i = 0; i < U.size(); ++i) {
        const scalar z = s.mesh.face_centres()[static_cast<std::size_t>(s.mesh.patches()[static_cast<std::size_t>(inlet)].start) + i][2];
        if (z < 0.55) {
            EXPECT_NEAR(U.values()[i][0] - plain.values()[i][0], eta * std::sqrt(9.81 / 0.6), 1e-12) << z;
        }
    }
}

TEST(WaveBoundaryConditions, ErrorsAtTheirEntry) {
    const std::vector<Vec3> Uc(600);
    const auto error_of = [&](const std::string& props) {
        Tank s(props, 0.6);
        WaveVelocity U(s.mesh, s.mesh.find_patch("inlet"), value_dict(), Uc);
        try {
            U.evaluate(Uc, s.context(1.0));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    std::string e = error_of("outlet { alpha alpha.water; waveModel shallowWaterAbsorption; nPaddle 1; }");
    EXPECT_NE(e.find("no entry for patch 'inlet'"), std::string::npos) << e;
    e = error_of("inlet { alpha alpha.water; waveModel StokesI; nPaddle 1; waveHeight 0.9; wavePeriod 2; }");
    EXPECT_NE(e.find("constant/waveProperties:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("exceeds the breaking limit"), std::string::npos) << e;
    EXPECT_NE(e.find("inlet / waveHeight"), std::string::npos) << e;
    e = error_of("inlet { alpha alpha.water; waveModel StokesI; nPaddle 3; waveHeight 0.05; wavePeriod 2; }");
    EXPECT_NE(e.find("one per patch"), std::string::npos) << e;
    e = error_of("inlet { alpha alpha.water; waveModel StokesIII; nPaddle 1; waveHeight 0.05; wavePeriod 2; }");
    EXPECT_NE(e.find("StokesIII"), std::string::npos) << e;
}

TEST(WaveBoundaryConditions, ReturnFlowCancelsTheWavesMeanMassFlux) {
    Tank s(std::string(stokes).replace(std::string(stokes).find("activeAbsorption no"), 19, "activeAbsorption no; returnFlow yes"), 0.6);
    Tank q(stokes, 0.6);
    const label inlet = s.mesh.find_patch("inlet");
    const std::vector<Vec3> Uc(static_cast<std::size_t>(s.mesh.n_cells()));
    WaveVelocity U(s.mesh, inlet, value_dict(), Uc);
    WaveVelocity plain(q.mesh, inlet, value_dict(), Uc);
    // Linear theory: the mean flux through the paddle is <eta u(0)> = a^2 omega coth(kh) / 2 (Stokes drift).
    vof::WaveParameters p;
    p.H = 0.05, p.T = 3, p.h = 0.6;
    const vof::StokesWave w(p, 1);
    const scalar a = 0.025, omega = 2 * std::numbers::pi / 3, kh = w.k() * 0.6;
    const scalar expected = a * a * omega / std::tanh(kh) / 2 / 0.6;
    // Over a period after the ramp, the flux the patch carries (U . S_f, inward S is -x) averages to zero with
    // the return flow and to the drift without it.
    const auto& faces = s.mesh.patches()[static_cast<std::size_t>(inlet)];
    scalar with = 0, without = 0;
    const int n = 200;
    for (int i = 0; i < n; ++i) {
        const double t = 3.0 + 3.0 * (i + 0.5) / n;
        U.evaluate(Uc, s.context(t));
        plain.evaluate(Uc, q.context(t));
        for (std::size_t f = 0; f < U.size(); ++f) {
            const scalar area = s.mesh.face_mag_areas()[static_cast<std::size_t>(faces.start) + f];
            with += U.values()[f][0] * area / 0.04 / n;   // per unit width (the tank is 0.04 m wide)
            without += plain.values()[f][0] * area / 0.04 / n;
        }
    }
    EXPECT_NEAR(without, expected * 0.6, 0.03 * expected * 0.6);
    EXPECT_NEAR(with, 0.0, 0.03 * expected * 0.6);
}
