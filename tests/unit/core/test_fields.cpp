#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "froude/core/bc/fixed_flux_pressure.hpp"
#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/field/field_io.hpp"
#include "froude/core/field/function1.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/output/xdmf_writer.hpp"
#include "test_helpers.hpp"

using namespace froude;
using froude::test::error_of;

namespace {

/// A 4 x 2 x 1 channel, sheared so that boundary faces are not orthogonal to their cells.
PolyMesh channel() {
    return block_mesh(parse_dictionary(R"D(
vertices ((0 0 0) (4 0 0) (4.5 2 0) (0.5 2 0) (0 0 1) (4 0 1) (4.5 2 1) (0.5 2 1));
blocks ( hex (0 1 2 3 4 5 6 7) (4 2 1) simpleGrading (1 1 1) );
boundary (
    inlet  { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    walls  { type wall; faces ((0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
)D", "blockMeshDict"));
}

BcRegistries registries() {
    BcRegistries r;
    register_bcs(r);
    return r;
}

template <class T>
VolField<T> field_from(const std::string& text, const PolyMesh& mesh, const std::string& name = "f") {
    ParseOptions opts;
    opts.etc_dirs = {std::filesystem::path(FROUDE_SOURCE_DIR) / "etc"};
    return vol_field_from_dict<T>(name, parse_dictionary(text, "0/" + name, opts), mesh, registries());
}

/// Every BC keeps its contract: value = a*cell + b and snGrad = c*cell + d agree with its values.
template <class T>
void expect_consistent(const VolField<T>& f) {
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        const auto& bc = f.boundary(p);
        if (bc.type() == "empty") continue;
        const auto vc = bc.value_coeffs();
        const auto gc = bc.gradient_coeffs();
        const Patch& patch = bc.patch();
        for (std::size_t i = 0; i < bc.size(); ++i) {
            const auto face = static_cast<std::size_t>(patch.start) + i;
            const auto cell = static_cast<std::size_t>(f.mesh().owner()[face]);
            const T x = f.cells()[cell];
            const Vec3 n = f.mesh().face_areas()[face] / f.mesh().face_mag_areas()[face];
            const double dc = 1.0 / dot(n, f.mesh().face_centres()[face] - f.mesh().cell_centres()[cell]);
            for (int c = 0; c < n_components_v<T>; ++c) {
                const double value = component(vc.internal[i], c) * component(x, c) + component(vc.boundary[i], c);
                EXPECT_NEAR(value, component(bc.values()[i], c), 1e-12) << bc.type() << " face " << i;
                const double grad = component(gc.internal[i], c) * component(x, c) + component(gc.boundary[i], c);
                EXPECT_NEAR(grad, dc * (component(bc.values()[i], c) - component(x, c)), 1e-10) << bc.type() << " face " << i;
            }
        }
    }
}

}  // namespace

TEST(Function1, ConstantTableSineRampScale) {
    const Dict d = parse_dictionary(R"D(
a 2.5;
b constant (1 2 3);
c table ((0 0) (1 10) (3 30));
s sine; sCoeffs { amplitude 2; frequency 0.25; level 1; }
r { type linearRamp; start 1; duration 2; }
q quarterSineRamp; qCoeffs { duration 1; }
v scale; vCoeffs { scale linearRamp; scaleCoeffs { duration 4; } value (2 0 0); }
)D", "d");
    EXPECT_DOUBLE_EQ(read_function1<scalar>(d, "a")->value(7), 2.5);
    EXPECT_EQ(read_function1<Vec3>(d, "b")->value(0), Vec3(1, 2, 3));
    const auto c = read_function1<scalar>(d, "c");
    EXPECT_DOUBLE_EQ(c->value(-1), 0);
    EXPECT_DOUBLE_EQ(c->value(0.5), 5);
    EXPECT_DOUBLE_EQ(c->value(2), 20);
    EXPECT_DOUBLE_EQ(c->value(9), 30);
    EXPECT_NEAR(read_function1<scalar>(d, "s")->value(1), 3.0, 1e-14);  // 2 sin(pi/2) + 1
    const auto r = read_function1<scalar>(d, "r");
    EXPECT_DOUBLE_EQ(r->value(0), 0);
    EXPECT_DOUBLE_EQ(r->value(2), 0.5);
    EXPECT_DOUBLE_EQ(r->value(5), 1);
    EXPECT_NEAR(read_function1<scalar>(d, "q")->value(0.5), std::sin(M_PI / 4), 1e-14);
    EXPECT_EQ(read_function1<Vec3>(d, "v")->value(2), Vec3(1, 0, 0));
}

TEST(Function1, RampForAVectorSaysUseScale) {
    const Dict d = parse_dictionary("v linearRamp; vCoeffs { duration 1; }", "d");
    const std::string m = error_of([&] { read_function1<Vec3>(d, "v"); });
    EXPECT_NE(m.find("'linearRamp' gives a scalar, but this entry needs a vector"), std::string::npos) << m;
}

TEST(Function1, TableTimesMustIncrease) {
    const Dict d = parse_dictionary("t table ((0 1) (0 2));", "d");
    EXPECT_NE(error_of([&] { read_function1<scalar>(d, "t"); }).find("table times must increase"), std::string::npos);
}

TEST(BoundaryConditions, FourCoefficientContractHolds) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField nonuniform List<vector> 8((1 2 3) (2 1 0) (0.5 0.5 1) (3 -1 2) (1 1 1) (2 2 2) (-1 0 4) (0 3 1));
boundaryField {
    inlet { type fixedValue; value uniform (1 0 0); }
    outlet { type inletOutlet; inletValue uniform (0 0 0); value uniform (0 0 0); }
    walls { type slip; }
    frontAndBack { type empty; }
}
)D", mesh, "U");
    U.correct_boundary();
    expect_consistent(U);
    auto p = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField nonuniform List<scalar> 8(1 2 3 4 5 6 7 8);
boundaryField {
    inlet { type fixedGradient; gradient uniform 2; }
    outlet { type fixedValue; value uniform 0; }
    walls { type zeroGradient; }
    frontAndBack { type empty; }
}
)D", mesh, "p");
    p.correct_boundary();
    expect_consistent(p);
    auto T = field_from<SymmTensor>(R"D(
dimensions [0 0 0 0 0 0 0];
internalField uniform (1 2 3 4 5 6);
boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform (0 0 0 0 0 0); } walls { type symmetry; } frontAndBack { type empty; } }
)D", mesh, "T");
    expect_consistent(T);
}

TEST(BoundaryConditions, SlipRemovesTheNormalComponent) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField uniform (1 2 3);
boundaryField { ".*" { type slip; } frontAndBack { type empty; } }
)D", mesh, "U");
    const auto& walls = U.boundary(static_cast<std::size_t>(mesh.find_patch("walls")));
    for (Vec3 v : walls.values()) {
        EXPECT_NEAR(v.y(), 0, 1e-14);  // the walls are y = 0 and y = 2
        EXPECT_DOUBLE_EQ(v.x(), 1);
    }
}

TEST(BoundaryConditions, InletOutletFollowsTheFlux) {
    const PolyMesh mesh = channel();
    auto k = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField uniform 5;
boundaryField { outlet { type inletOutlet; inletValue uniform 1; } ".*" { type zeroGradient; } frontAndBack { type empty; } }
)D", mesh, "k");
    auto& out = k.boundary(static_cast<std::size_t>(mesh.find_patch("outlet")));
    std::vector<scalar> phi(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    const Patch& outlet = mesh.patches()[static_cast<std::size_t>(mesh.find_patch("outlet"))];
    phi[static_cast<std::size_t>(outlet.start)] = -1.0;     // first face inflow
    phi[static_cast<std::size_t>(outlet.start) + 1] = 2.0;  // second outflow
    out.evaluate(k.cells(), BcContext{0, 0, phi});
    EXPECT_DOUBLE_EQ(out.values()[0], 1);
    EXPECT_DOUBLE_EQ(out.values()[1], 5);
    expect_consistent(k);
}

TEST(BoundaryConditions, UniformFixedValueFollowsTime) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField {
    inlet { type uniformFixedValue; uniformValue table ((0 (0 0 0)) (2 (4 0 0))); }
    ".*" { type noSlip; }
    frontAndBack { type empty; }
}
)D", mesh, "U");
    U.correct_boundary({0.5, 0.1, {}});
    EXPECT_EQ(U.boundary(0).values()[0], Vec3(1, 0, 0));
    EXPECT_EQ(U.boundary(2).values()[0], Vec3(0, 0, 0));
}

TEST(BoundaryConditions, PatchGroupsPatternsAndConstraintTypes) {
    const PolyMesh mesh = channel();
    // `wall` is the walls patch's group; empty comes from setConstraintTypes.
    auto p = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField {
    #includeEtc "caseDicts/setConstraintTypes"
    "(inlet|outlet)" { type fixedValue; value uniform 1; }
    wall { type zeroGradient; }
}
)D", mesh, "p");
    EXPECT_EQ(p.boundary(0).type(), "fixedValue");
    EXPECT_EQ(p.boundary(1).type(), "fixedValue");
    EXPECT_EQ(p.boundary(2).type(), "zeroGradient");
    EXPECT_EQ(p.boundary(3).type(), "empty");
}

TEST(BoundaryConditions, UnknownTypeListsRegisteredOnes) {
    const PolyMesh mesh = channel();
    const std::string m = error_of([&] {
        field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\nboundaryField {\n"
                           "  inlet { type fixedValeu; value uniform 0; }\n  \".*\" { type zeroGradient; }\n  frontAndBack { type empty; } }",
                           mesh, "p");
    });
    EXPECT_NE(m.find("0/p:4:16: unknown boundary condition 'fixedValeu'"), std::string::npos) << m;
    EXPECT_NE(m.find("valid choices: calculated, cyclic, empty, fixedFluxPressure, fixedGradient, fixedValue,"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'fixedValue'?"), std::string::npos) << m;
}

TEST(BoundaryConditions, MissingPatchesAreAllReported) {
    const PolyMesh mesh = channel();
    const std::string m = error_of([&] {
        field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\nboundaryField { walls { type zeroGradient; } frontAndBack { type empty; } }", mesh, "p");
    });
    EXPECT_NE(m.find("no boundary condition for patch 'inlet' (type patch) in field p"), std::string::npos) << m;
    EXPECT_NE(m.find("no boundary condition for patch 'outlet'"), std::string::npos) << m;
}

TEST(BoundaryConditions, EmptyPatchNeedsEmptyCondition) {
    const PolyMesh mesh = channel();
    const std::string m = error_of([&] {
        field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\nboundaryField { \".*\" { type zeroGradient; } frontAndBack { type zeroGradient; } }", mesh, "p");
    });
    EXPECT_NE(m.find("patch 'frontAndBack' is of type empty, so its condition must be 'empty', not 'zeroGradient'"), std::string::npos) << m;
}

TEST(BoundaryConditions, AnEmptyPatchMatchedOnlyByAPatternIsEmpty) {
    // OpenFOAM's order: name, groups, then patterns, except that an empty patch no name or group
    // matches takes the empty condition (a ".*" entry then covers the other patches only).
    const PolyMesh mesh = channel();
    const auto f = field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\nboundaryField { \".*\" { type zeroGradient; } }", mesh, "p");
    const label p = mesh.find_patch("frontAndBack");
    ASSERT_GE(p, 0);
    EXPECT_EQ(f.boundary(static_cast<std::size_t>(p)).type(), "empty");
    EXPECT_EQ(f.boundary(static_cast<std::size_t>(mesh.find_patch("walls"))).type(), "zeroGradient");
}

TEST(BoundaryConditions, WrongValueCountNamesTheEntry) {
    const PolyMesh mesh = channel();
    const std::string m = error_of([&] {
        field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar> 3(1 2 3);\nboundaryField { \".*\" { type zeroGradient; } frontAndBack { type empty; } }", mesh, "p");
    });
    EXPECT_NE(m.find("0/p:2:1: field has 3 values but 8 are needed"), std::string::npos) << m;
}

namespace {

void field_round_trip(bool binary) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField nonuniform List<vector> 8((0.1 0.2 0.3) (1e-7 2 3) (0.333333333333333 1 2) (3 -1 2) (1 1 1) (2 2 2) (-1 0 4) (0 3 1));
boundaryField { inlet { type fixedValue; value nonuniform List<vector> 2((1 0 0) (0.7 0 0)); } ".*" { type noSlip; } frontAndBack { type empty; } }
)D", mesh, "U");
    const std::string text = write_vol_field(U, "0.5", 6, binary);
    const Dict d = parse_dictionary(text, "0.5/U");
    const auto back = vol_field_from_dict<Vec3>("U", d, mesh, registries());
    for (std::size_t c = 0; c < U.cells().size(); ++c) {
        for (int k = 0; k < 3; ++k) {
            if (binary) {
                EXPECT_EQ(back.cells()[c][k], U.cells()[c][k]);
            } else {
                EXPECT_NEAR(back.cells()[c][k], U.cells()[c][k], 5e-6 * std::abs(U.cells()[c][k]) + 1e-300);
            }
        }
    }
    EXPECT_EQ(back.boundary(0).values()[1], Vec3(0.7, 0, 0));
    EXPECT_EQ(back.boundary(1).type(), "noSlip");
}

}  // namespace

TEST(FieldIO, AsciiRoundTripWithinWritePrecision) { field_round_trip(false); }
TEST(FieldIO, BinaryRoundTripIsBitExact) { field_round_trip(true); }

TEST(FieldIO, Hdf5RoundTripIsBitExactAndToFoamReadsBack) {
    const PolyMesh mesh = channel();
    auto p = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField nonuniform List<scalar> 8(0.1 0.2 0.30000000000000004 4 5 6 7 1e-300);
boundaryField { inlet { type fixedGradient; gradient uniform 0.1; } ".*" { type zeroGradient; } frontAndBack { type empty; } }
)D", mesh, "p");
    const auto dir = std::filesystem::temp_directory_path() / "froude_h5_case";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    TimeData t;
    t.time = 0.005;
    t.time_name = "0.005";
    t.fields.push_back(to_field_data(p, 17));
    write_time_h5(mesh, dir, t);
    EXPECT_TRUE(std::filesystem::exists(dir / "froude_h5_case.xdmf"));
    const TimeData back = read_time_h5(dir / "froude" / "0.005.h5");
    EXPECT_EQ(back.time, 0.005);
    ASSERT_EQ(back.fields.size(), 1u);
    EXPECT_EQ(back.fields[0].values, t.fields[0].values);  // bit-exact
    EXPECT_EQ(back.fields[0].patches[0].values, t.fields[0].patches[0].values);
    // toFoam's text parses back to the same field.
    const Dict d = parse_dictionary(write_field_data(back.fields[0], "0.005", 17, false), "0.005/p");
    const auto again = vol_field_from_dict<scalar>("p", d, mesh, registries());
    for (std::size_t c = 0; c < 8; ++c) EXPECT_EQ(again.cells()[c], p.cells()[c]);
    EXPECT_EQ(again.boundary(0).type(), "fixedGradient");
}

TEST(FieldIO, Hdf5WriteKilledBeforeRenameKeepsPreviousTime) {
    const PolyMesh mesh = channel();
    auto p = field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField uniform 1;\nboundaryField { \".*\" { type zeroGradient; } frontAndBack { type empty; } }", mesh, "p");
    const auto dir = std::filesystem::temp_directory_path() / "froude_h5_crash";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    TimeData t;
    t.time = 1;
    t.time_name = "1";
    t.fields.push_back(to_field_data(p, 17));
    write_time_h5(mesh, dir, t);
    t.fields[0].values.assign(8, 2.0);
    set_atomic_write_hook([](const std::filesystem::path&) { throw std::runtime_error("killed"); });
    EXPECT_THROW(write_time_h5(mesh, dir, t), std::runtime_error);
    set_atomic_write_hook({});
    EXPECT_EQ(read_time_h5(dir / "froude" / "1.h5").fields[0].values, std::vector<double>(8, 1.0));
    for (const auto& e : std::filesystem::directory_iterator(dir / "froude"))
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(FieldIO, RestartRestoresFieldsBitForBit) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField nonuniform List<vector> 8((0.1 0.2 0.3) (1e-7 2 3) (0.333333333333333 1 2) (3 -1 2) (1 1 1) (2 2 2) (-1 0 4) (0 3 1));
boundaryField {
    inlet { type uniformFixedValue; uniformValue table ((0 (0 0 0)) (1 (0.3 0 0))); }
    outlet { type inletOutlet; inletValue uniform (0 0 0); }
    walls { type slip; }
    frontAndBack { type empty; }
}
)D", mesh, "U");
    U.correct_boundary({0.7, 0.1, {}});
    const auto dir = std::filesystem::temp_directory_path() / "froude_restart";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write_time_h5(mesh, dir, TimeData{0.7, "0.7", {to_field_data(U, 17)}, {}});
    const TimeData back = read_time_h5(dir / "froude" / "0.7.h5");
    const auto R = restore_vol_field<Vec3>(back.fields[0], mesh, registries());
    for (std::size_t c = 0; c < U.cells().size(); ++c) EXPECT_EQ(R.cells()[c], U.cells()[c]);
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        EXPECT_EQ(R.boundary(p).type(), U.boundary(p).type());
        for (std::size_t i = 0; i < U.boundary(p).size(); ++i) EXPECT_EQ(R.boundary(p).values()[i], U.boundary(p).values()[i]);
    }
    EXPECT_EQ(R.boundary(0).values()[0], Vec3(0.21, 0, 0));
}

TEST(BoundaryConditions, SchemaReportsMissingAndMistypedParameters) {
    const PolyMesh mesh = channel();
    const std::string m = error_of([&] {
        field_from<scalar>("dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\nboundaryField {\n"
                           "  inlet { type fixedValue; }\n  outlet { type fixedGradient; gradient abc; }\n"
                           "  walls { type inletOutlet; }\n  frontAndBack { type empty; } }",
                           mesh, "p");
    });
    EXPECT_NE(m.find("0/p:4:3: fixedValue needs 'value' (field: the face values)"), std::string::npos) << m;
    EXPECT_NE(m.find("0/p:5:41: bad value for 'gradient'"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 'uniform value' or 'nonuniform List<...> N(...)', found 'abc'"), std::string::npos) << m;
    EXPECT_NE(m.find("inletOutlet needs 'inletValue'"), std::string::npos) << m;
}

TEST(BoundaryConditions, EveryConditionDeclaresItsParameters) {
    BcRegistries r;
    register_bcs(r);
    for (const auto& name : r.vector_bcs.names()) {
        EXPECT_EQ(r.vector_bcs.schema(name).model(), name);
        EXPECT_FALSE(r.vector_bcs.schema(name).summary().empty()) << name;
    }
    EXPECT_EQ(r.scalar_bcs.schema("fixedValue").help_text(), "fixedValue: prescribed face value\n  value           (field, required) the face values\n");
}

namespace {
/// A flux on every face of the channel: `inflow` on the inlet's faces (negative), `outflow` on the
/// outlet's, zero elsewhere.
std::vector<scalar> channel_flux(const PolyMesh& mesh, scalar inflow, scalar outflow) {
    std::vector<scalar> phi(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    for (const char* name : {"inlet", "outlet"}) {
        const Patch& p = mesh.patches()[static_cast<std::size_t>(mesh.find_patch(name))];
        for (label f = p.start; f < p.start + p.size; ++f) phi[static_cast<std::size_t>(f)] = name[0] == 'i' ? inflow : outflow;
    }
    return phi;
}
}  // namespace

TEST(BoundaryConditions, OutletInletFixesTheValueOnlyWhereTheFluxLeaves) {
    const PolyMesh mesh = channel();
    auto k = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField uniform 5;
boundaryField { ".*" { type outletInlet; outletValue uniform 1; } walls { type zeroGradient; } frontAndBack { type empty; } }
)D", mesh, "k");
    const auto phi = channel_flux(mesh, -1.0, 2.0);
    k.correct_boundary(BcContext{0, 0, phi});
    for (scalar v : k.boundary(static_cast<std::size_t>(mesh.find_patch("outlet"))).values()) EXPECT_DOUBLE_EQ(v, 1);
    for (scalar v : k.boundary(static_cast<std::size_t>(mesh.find_patch("inlet"))).values()) EXPECT_DOUBLE_EQ(v, 5);
    expect_consistent(k);
}

TEST(BoundaryConditions, FlowRateInletVelocityCarriesTheFlowRateNormalToThePatch) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField { inlet { type flowRateInletVelocity; volumetricFlowRate table ((0 0) (1 4)); }
                ".*" { type noSlip; } frontAndBack { type empty; } }
)D", mesh, "U");
    U.correct_boundary(BcContext{0.5, 0, {}});
    const auto& inlet = U.boundary(static_cast<std::size_t>(mesh.find_patch("inlet")));
    scalar Q = 0;
    for (std::size_t i = 0; i < inlet.size(); ++i) {
        const auto f = static_cast<std::size_t>(inlet.patch().start) + i;
        Q -= dot(mesh.face_areas()[f], inlet.values()[i]);
        EXPECT_NEAR(mag(cross(inlet.values()[i], mesh.face_areas()[f])), 0, 1e-14);  // normal to the face
    }
    EXPECT_NEAR(Q, 2.0, 1e-12);  // Q(0.5) from the table
    expect_consistent(U);
    EXPECT_NE(error_of([&] {
                  field_from<Vec3>("dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0); boundaryField { inlet { type "
                                   "flowRateInletVelocity; massFlowRate constant 1; } \".*\" { type noSlip; } frontAndBack { type empty; } }",
                                   mesh, "U");
              }).find("volumetricFlowRate"),
              std::string::npos);
}

TEST(BoundaryConditions, TotalPressureSubtractsTheDynamicHeadOnInflowOnly) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField uniform (3 4 0);
boundaryField { ".*" { type zeroGradient; } frontAndBack { type empty; } }
)D", mesh, "U");
    auto p = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { "(inlet|outlet)" { type totalPressure; p0 uniform 10; } walls { type zeroGradient; } frontAndBack { type empty; } }
)D", mesh, "p");
    const auto phi = channel_flux(mesh, -1.0, 1.0);
    p.correct_boundary(BcContext{0, 0, phi, &U});
    for (scalar v : p.boundary(static_cast<std::size_t>(mesh.find_patch("inlet"))).values()) EXPECT_DOUBLE_EQ(v, 10 - 12.5);
    for (scalar v : p.boundary(static_cast<std::size_t>(mesh.find_patch("outlet"))).values()) EXPECT_DOUBLE_EQ(v, 10);
    expect_consistent(p);
}

TEST(BoundaryConditions, PressureInletOutletVelocityKeepsOnlyTheNormalPartOnInflow) {
    const PolyMesh mesh = channel();
    auto U = field_from<Vec3>(R"D(
dimensions [0 1 -1 0 0 0 0];
internalField uniform (2 1 0);
boundaryField { "(inlet|outlet)" { type pressureInletOutletVelocity; value uniform (0 0 0); } walls { type noSlip; } frontAndBack { type empty; } }
)D", mesh, "U");
    const auto phi = channel_flux(mesh, -1.0, 1.0);
    U.correct_boundary(BcContext{0, 0, phi});
    const auto& in = U.boundary(static_cast<std::size_t>(mesh.find_patch("inlet")));
    const auto& out = U.boundary(static_cast<std::size_t>(mesh.find_patch("outlet")));
    for (std::size_t i = 0; i < in.size(); ++i) {
        const auto f = static_cast<std::size_t>(in.patch().start) + i;
        const Vec3 n = mesh.face_areas()[f] / mesh.face_mag_areas()[f];
        const Vec3 expected = n * dot(n, Vec3{2, 1, 0});  // the inlet of the sheared channel is not axis-aligned
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(in.values()[i][c], expected[c], 1e-14);
    }
    for (const Vec3& v : out.values()) EXPECT_EQ(v, (Vec3{2, 1, 0}));
    expect_consistent(U);
}

TEST(BoundaryConditions, FixedFluxPressureTakesTheGradientItIsGiven) {
    const PolyMesh mesh = channel();
    auto p = field_from<scalar>(R"D(
dimensions [0 2 -2 0 0 0 0];
internalField uniform 1;
boundaryField { walls { type fixedFluxPressure; } ".*" { type zeroGradient; } frontAndBack { type empty; } }
)D", mesh, "p");
    auto& walls = dynamic_cast<FixedFluxPressure&>(p.boundary(static_cast<std::size_t>(mesh.find_patch("walls"))));
    for (scalar v : walls.values()) EXPECT_DOUBLE_EQ(v, 1);  // gradient 0 by default
    walls.set_gradient(std::vector<scalar>(walls.size(), 2.0));
    p.correct_boundary();
    expect_consistent(p);
    EXPECT_NE(walls.write(6, false).find("gradient"), std::string::npos);
}
