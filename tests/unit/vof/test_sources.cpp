// libvof's sources: the sponge layer's sink rho a_s xi^2 (U - U_ref) over its slab, the relaxation zone's
// weights, exact target phase fraction and wave velocity, and the errors of a zone outside the mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/sources/fv_sources.hpp"
#include "froude/vof/sources/register_vof_sources.hpp"
#include "froude/vof/waves/stokes_waves.hpp"
#include "../core/test_helpers.hpp"

using namespace froude;
namespace fs = std::filesystem;

namespace {

/// A scratch directory of this test alone: ctest runs the tests of one executable in parallel processes.
fs::path scratch_dir(const std::string& base) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return fs::temp_directory_path() / (base + "_" + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(::getpid()));
}

/// A 2-D tank 2 m long, 0.75 m high (z up), 40 x 15 cells of 0.05 m.
PolyMesh tank() {
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (2 0 0) (2 0.04 0) (0 0.04 0) (0 0 0.75) (2 0 0.75) (2 0.04 0.75) (0 0.04 0.75));
blocks ( hex (0 1 2 3 4 5 6 7) (40 1 15) simpleGrading (1 1 1) );
boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 3 2 1) (4 5 6 7)); } sides { type empty; faces ((0 1 5 4) (3 7 6 2)); } );
)", "blockMeshDict"));
}

const char* kWaves = R"(
inlet { alpha alpha.water; waveModel StokesI; waveHeight 0.04; wavePeriod 1.2; rampTime 0; }
)";

struct TankCase {
    fs::path dir;
    PolyMesh mesh = tank();
    Dict schemes = parse_dictionary("ddtSchemes { default Euler; }", "system/fvSchemes");
    Time time;
    FvContext fv;
    std::ostringstream out;
    Log log{out, false};
    std::unique_ptr<Case> cs;
    VolField<Vec3> U = calculated_field<Vec3>("U", mesh, std::vector<Vec3>(600, Vec3{1, 0, 0}));
    VolField<scalar> rho = calculated_field<scalar>("rho", mesh, std::vector<scalar>(600, 1000.0));
    VolField<scalar> alpha = calculated_field<scalar>("alpha.water", mesh, std::vector<scalar>(600, 0.0));

    TankCase(const std::string& fv_options, double t)
        : dir(scratch_dir("froude_vof_sources")), time(control(), t), fv(mesh, schemes, time) {
        fs::remove_all(dir);
        fs::create_directories(dir / "constant");
        std::ofstream(dir / "constant/fvOptions") << fv_options;
        std::ofstream(dir / "constant/g") << "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n";
        std::ofstream(dir / "constant/waveProperties") << kWaves;
        cs = std::make_unique<Case>(dir);
    }
    ~TankCase() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    TankCase(const TankCase&) = delete;
    TankCase& operator=(const TankCase&) = delete;
    static RunControl control() {
        RunControl rc;
        rc.delta_t = 0.01;
        rc.end_time = 10;
        return rc;
    }
    FvSources sources() {
        SourceRegistry r = core_source_registry();
        vof::register_vof_sources(r);
        return FvSources({*cs, fv, log}, r);
    }
};

}  // namespace

TEST(SpongeLayer, SinkGrowsWithTheSquareOfTheDepthIntoTheZone) {
    TankCase c(R"(
sponge { type spongeLayer; origin (1.5 0 0); direction (2 0 0); length 0.5; coefficient 8; Uref (0.25 0 0); }
)", 0);
    const FvSources sources = c.sources();
    FvMatrix<Vec3> eqn(c.fv, c.U);
    sources.add(eqn, &c.rho);
    const scalar V = 0.05 * 0.04 * 0.05;
    int in_zone = 0;
    for (label i = 0; i < c.mesh.n_cells(); ++i) {
        const scalar x = c.mesh.cell_centres()[static_cast<std::size_t>(i)][0];
        const scalar xi = (x - 1.5) / 0.5;
        const scalar expected = xi > 0 ? 1000.0 * 8 * xi * xi * V : 0.0;
        in_zone += xi > 0;
        EXPECT_NEAR(eqn.matrix().diag(i), expected, 1e-12) << i;
        EXPECT_NEAR(eqn.source()[static_cast<std::size_t>(i)][0], 0.25 * expected, 1e-12) << i;
    }
    EXPECT_EQ(in_zone, 150);
    EXPECT_NE(c.out.str().find("150 cells"), std::string::npos) << c.out.str();
    // Kinematic (no density): the sink is a_s xi^2 (U - U_ref).
    FvMatrix<Vec3> kinematic(c.fv, c.U);
    sources.add(kinematic);
    EXPECT_NEAR(kinematic.matrix().diag(599), 8 * 0.95 * 0.95 * V, 1e-14);
}

TEST(SpongeLayer, ZoneOutsideTheMeshIsAnError) {
    TankCase c("sponge { type spongeLayer; origin (2.5 0 0); direction (1 0 0); length 1; coefficient 8; }", 0);
    const std::string e = test::error_of([&] { c.sources(); });
    EXPECT_NE(e.find("holds no cell of the mesh"), std::string::npos) << e;
    EXPECT_NE(e.find("origin"), std::string::npos) << e;
    TankCase d("sponge { type spongeLayer; origin (1.5 0 0); direction (1 0 0); length 1; coefficient -1; }", 0);
    EXPECT_NE(test::error_of([&] { d.sources(); }).find("must be positive"), std::string::npos);
}

TEST(RelaxationZone, CalmTargetBlendsAlphaWithTheExponentialWeight) {
    // Still water 0.37 m deep: the row of cells 0.35-0.40 is 40 % wet.
    TankCase c("calm { type relaxationZone; origin (1 0 0); direction (1 0 0); length 1; waterDepth 0.37; seaLevel 0.37; }", 0);
    FvSources sources = c.sources();
    sources.correct(c.alpha);
    const auto a = c.alpha.cells();
    for (label i = 0; i < c.mesh.n_cells(); ++i) {
        const Vec3& x = c.mesh.cell_centres()[static_cast<std::size_t>(i)];
        const scalar xi = x[0] - 1.0;
        const scalar w = xi > 0 ? std::max(1 - (std::exp(std::pow(xi, 3.5)) - 1) / (std::numbers::e - 1), 0.01) : 1.0;
        const scalar target = x[2] < 0.35 ? 1.0 : x[2] < 0.4 ? 0.4 : 0.0;
        EXPECT_NEAR(a[static_cast<std::size_t>(i)], (1 - w) * target, 1e-12) << i;
    }
    // The velocity relaxes to rest: c = rho (1 - w) / (w dt) on the diagonal, no source.
    FvMatrix<Vec3> eqn(c.fv, c.U);
    sources.add(eqn, &c.rho);
    const label last = 39;  // bottom row, x = 1.975: xi = 0.975
    const scalar w = 1 - (std::exp(std::pow(0.975, 3.5)) - 1) / (std::numbers::e - 1);
    EXPECT_NEAR(eqn.matrix().diag(last), 1000 * (1 - w) / (w * 0.01) * 0.05 * 0.04 * 0.05, 1e-9);
    EXPECT_EQ(eqn.source()[static_cast<std::size_t>(last)][0], 0.0);
}

TEST(RelaxationZone, WaveTargetFollowsTheTheory) {
    TankCase c("gen { type relaxationZone; origin (1 0 0); direction (-1 0 0); length 1; waterDepth 0.5; seaLevel 0.5; waves inlet; }", 0.3);
    const FvSources sources = c.sources();
    FvMatrix<Vec3> eqn(c.fv, c.U);
    sources.add(eqn, &c.rho);
    vof::WaveParameters p;
    p.H = 0.04, p.T = 1.2, p.h = 0.5, p.phase = 1.5 * std::numbers::pi;
    const vof::StokesWave theory(p, 1);
    // A submerged cell near the inlet: the target is the wave's velocity at its centre.
    const label cell = 40 * 3 + 2;
    const Vec3 x = c.mesh.cell_centres()[static_cast<std::size_t>(cell)];
    const Vec3 u = theory.velocity({x[0], x[1], x[2] - 0.5}, 0.3);
    const scalar diag = eqn.matrix().diag(cell);
    ASSERT_GT(diag, 0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eqn.source()[static_cast<std::size_t>(cell)][k] / diag, u[k], 1e-12) << k;
    EXPECT_NE(c.out.str().find("StokesI waves of waveProperties entry 'inlet'"), std::string::npos) << c.out.str();
    TankCase d("gen { type relaxationZone; origin (1 0 0); direction (-1 0 0); length 1; waterDepth 0.5; waves outlet; }", 0);
    EXPECT_NE(test::error_of([&] { d.sources(); }).find("no entry 'outlet' in constant/waveProperties"), std::string::npos);
}
