// Finite-volume sources (constant/fvOptions): semiImplicitSource's Su + Sp psi in absolute and specific
// volume modes, cell selections (all, cellZone), the activity window, and the errors a wrong source gives.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/sources/fv_sources.hpp"
#include "test_helpers.hpp"

using namespace froude;
namespace fs = std::filesystem;

namespace {

/// A scratch directory of this test alone: ctest runs the tests of one executable in parallel processes.
fs::path scratch_dir(const std::string& base) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return fs::temp_directory_path() / (base + "_" + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(::getpid()));
}

/// A 1 x 0.1 x 0.1 channel of 10 cells; the last 4 (x > 0.6) form cellZone 'disk'.
PolyMesh channel() {
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (0.6 0 0) (0.6 0.1 0) (0 0.1 0) (0 0 0.1) (0.6 0 0.1) (0.6 0.1 0.1) (0 0.1 0.1)
          (1 0 0) (1 0.1 0) (1 0 0.1) (1 0.1 0.1));
blocks ( hex (0 1 2 3 4 5 6 7) (6 1 1) simpleGrading (1 1 1)
         hex (1 8 9 2 5 10 11 6) disk (4 1 1) simpleGrading (1 1 1) );
boundary ( walls { type wall; faces ((0 4 7 3) (8 9 11 10)); } );
)", "blockMeshDict"));
}

struct SourceCase {
    fs::path dir;
    PolyMesh mesh = channel();
    Dict schemes = parse_dictionary("ddtSchemes { default Euler; }", "system/fvSchemes");
    Time time;
    FvContext fv;
    std::ostringstream out;
    Log log{out, false};
    std::unique_ptr<Case> cs;
    VolField<Vec3> U = calculated_field<Vec3>("U", mesh, std::vector<Vec3>(10, Vec3{2, 0, 0}));
    VolField<scalar> k = calculated_field<scalar>("k", mesh, std::vector<scalar>(10, 0.5));

    explicit SourceCase(const std::string& fv_options, double t = 0)
        : dir(scratch_dir("froude_sources")), time(control(), t), fv(mesh, schemes, time) {
        fs::remove_all(dir);
        fs::create_directories(dir / "constant");
        std::ofstream(dir / "constant/fvOptions") << fv_options;
        cs = std::make_unique<Case>(dir);
    }
    ~SourceCase() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    SourceCase(const SourceCase&) = delete;
    SourceCase& operator=(const SourceCase&) = delete;
    static RunControl control() {
        RunControl rc;
        rc.delta_t = 0.1;
        rc.end_time = 10;
        return rc;
    }
    FvSources sources() { return FvSources({*cs, fv, log}, core_source_registry()); }
};

}  // namespace

TEST(SemiImplicitSource, AbsoluteRatesSpreadOverTheZoneVolume) {
    SourceCase c(R"(
momentumSource
{
    type            semiImplicitSource;
    selectionMode   cellZone;
    cellZone        disk;
    volumeMode      absolute;
    injectionRateSuSp { U ((0 0 0.008) -0.004); }
}
)");
    const FvSources sources = c.sources();
    ASSERT_EQ(sources.size(), 1u);
    FvMatrix<Vec3> eqn(c.fv, c.U);
    sources.add(eqn);
    // The zone is 0.4 x 0.1 x 0.1 = 0.004 m^3: Su = (0 0 2) and Sp = -1 per unit volume; a cell is 0.001 m^3.
    for (label i = 0; i < 10; ++i) {
        const bool in_zone = i >= 6;
        EXPECT_NEAR(eqn.matrix().diag(i), in_zone ? 0.001 : 0.0, 1e-15) << i;
        EXPECT_NEAR(eqn.source()[static_cast<std::size_t>(i)][2], in_zone ? 0.002 : 0.0, 1e-15) << i;
    }
    EXPECT_NE(c.out.str().find("cellZone 'disk': 4 cells, 0.004 m^3"), std::string::npos) << c.out.str();
}

TEST(SemiImplicitSource, SpecificPositiveSpIsExplicit) {
    SourceCase c(R"(
heat { type semiImplicitSource; selectionMode all; volumeMode specific; injectionRateSuSp { k (3 2); } }
)");
    const FvSources sources = c.sources();
    FvMatrix<scalar> eqn(c.fv, c.k);
    sources.add(eqn);
    // S = 3 + 2 k = 4 per unit volume, all explicit: the diagonal stays empty.
    for (label i = 0; i < 10; ++i) {
        EXPECT_EQ(eqn.matrix().diag(i), 0.0);
        EXPECT_NEAR(eqn.source()[static_cast<std::size_t>(i)], 0.004, 1e-15);
    }
    // A source of another field leaves U's equation alone.
    FvMatrix<Vec3> ueqn(c.fv, c.U);
    sources.add(ueqn);
    EXPECT_EQ(ueqn.source()[0][0], 0.0);
}

TEST(SemiImplicitSource, CoeffsSubDictionaryAndActivityWindow) {
    SourceCase c(R"(
s { type semiImplicitSource; active yes;
    semiImplicitSourceCoeffs { timeStart 1; duration 0.5; selectionMode all; volumeMode specific; injectionRateSuSp { k (1 0); } } }
off { type semiImplicitSource; active no; selectionMode all; volumeMode specific; injectionRateSuSp { k (5 0); } }
)", 1.2);
    const FvSources sources = c.sources();
    ASSERT_EQ(sources.size(), 1u);
    EXPECT_TRUE(sources[0].applies_to("k", 1.2));
    EXPECT_FALSE(sources[0].applies_to("k", 0.9));
    EXPECT_FALSE(sources[0].applies_to("k", 1.6));
    FvMatrix<scalar> eqn(c.fv, c.k);
    sources.add(eqn);
    EXPECT_NEAR(eqn.source()[3], 0.001, 1e-15);
}

TEST(FvSources, ErrorsNameTheEntry) {
    {
        SourceCase c("s { type semiImplicitSorce; selectionMode all; volumeMode specific; injectionRateSuSp { k (1 0); } }");
        const std::string e = test::error_of([&] { c.sources(); });
        EXPECT_NE(e.find("unknown finite volume source 'semiImplicitSorce'"), std::string::npos) << e;
        EXPECT_NE(e.find("semiImplicitSource"), std::string::npos) << e;
    }
    {
        SourceCase c("s { type semiImplicitSource; selectionMode cellZone; cellZone disc; volumeMode specific; injectionRateSuSp { k (1 0); } }");
        const std::string e = test::error_of([&] { c.sources(); });
        EXPECT_NE(e.find("no cellZone 'disc'"), std::string::npos) << e;
        EXPECT_NE(e.find("disk"), std::string::npos) << e;
        EXPECT_NE(e.find("constant/fvOptions"), std::string::npos) << e;
    }
    {
        SourceCase c("s { type semiImplicitSource; selectionMode all; volumeMode specific; injectionRateSuSp { T (1 0); } }");
        const FvSources sources = c.sources();
        const std::string e = test::error_of([&] { sources.check_fields({"U", "k"}); });
        EXPECT_NE(e.find("acts on field 'T', which this solver does not solve"), std::string::npos) << e;
    }
    {
        SourceCase c("s { type semiImplicitSource; selectionMode all; volumeMode specific; injectionRateSuSp { U (1 0); } }");
        const FvSources sources = c.sources();
        FvMatrix<Vec3> eqn(c.fv, c.U);
        const std::string e = test::error_of([&] { sources.add(eqn); });
        EXPECT_NE(e.find("given as a scalar"), std::string::npos) << e;
    }
}
