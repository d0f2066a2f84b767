// libvof boundary conditions: p_rgh from a static or total pressure, the free-level inlet and
// outlet conditions (flow rate and phase mean carried exactly), and the contact angle turning the
// interface normal at a wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/zero_gradient.hpp"
#include "froude/core/field/calculated_field.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/util/error.hpp"
#include "froude/vof/bc/register_vof_bcs.hpp"
#include "froude/vof/interface_properties.hpp"

using namespace froude;

namespace {

/// A 2-D channel of n x n cells on [0, 1] x [0, 1]: inlet (x = 0), outlet (x = 1), walls
/// (y = 0, y = 1), frontAndBack empty.
PolyMesh channel(int n) {
    const std::string N = std::to_string(n);
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + N + " " + N + R"( 1) simpleGrading (1 1 1) );
boundary (
    inlet { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
)", "blockMeshDict"));
}

const Dict& dict_of(const std::string& text) {
    static std::map<std::string, Dict> dicts;
    auto it = dicts.find(text);
    if (it == dicts.end()) it = dicts.emplace(text, parse_dictionary(text, "0/field")).first;
    return it->second;
}

BcRegistries vof_registries() {
    BcRegistries r;
    register_bcs(r);
    register_vof_bcs(r);
    return r;
}

/// A field with `special` on patch `patch` and zeroGradient (empty) elsewhere.
template <class T>
VolField<T> field_with(const PolyMesh& m, const std::string& name, std::vector<T> cells, std::size_t patch, const std::string& special) {
    const BcRegistries r = vof_registries();
    typename VolField<T>::Boundary bcs;
    for (std::size_t p = 0; p < m.patches().size(); ++p) {
        const std::string text = p == patch ? special : m.patches()[p].type == "empty" ? "type empty;" : "type zeroGradient;";
        const Dict& d = dict_of(text);
        bcs.push_back(r.get<T>().create(d.get<std::string>("type"), d.at("type"), m, static_cast<label>(p), d, std::span<const T>(cells)));
    }
    return VolField<T>(name, m, {}, std::move(cells), std::move(bcs));
}

/// Water (alpha = 1) below y = level, air above.
std::vector<scalar> water_below(const PolyMesh& m, scalar level) {
    std::vector<scalar> a(static_cast<std::size_t>(m.n_cells()));
    for (std::size_t c = 0; c < a.size(); ++c) a[c] = m.cell_centres()[c][1] < level ? 1.0 : 0.0;
    return a;
}

}  // namespace

TEST(VofBoundaryConditions, PrghPressureSubtractsTheHydrostaticPart) {
    const PolyMesh m = channel(4);
    auto p_rgh = field_with<scalar>(m, "p_rgh", std::vector<scalar>(16, 0.0), 1, "type prghPressure; p uniform 100;");
    auto rho = calculated_field<scalar>("rho", m, std::vector<scalar>(16, 1000.0));
    std::vector<scalar> ghf(static_cast<std::size_t>(m.n_faces()));
    for (std::size_t f = 0; f < ghf.size(); ++f) ghf[f] = -9.81 * m.face_centres()[f][1];
    BcContext ctx;
    ctx.rho = &rho;
    ctx.ghf = ghf;
    p_rgh.correct_boundary(ctx);
    const Patch& out = m.patches()[1];
    for (std::size_t i = 0; i < p_rgh.boundary(1).size(); ++i) {
        EXPECT_NEAR(p_rgh.boundary(1).values()[i], 100 - 1000 * ghf[static_cast<std::size_t>(out.start) + i], 1e-9);
    }
    // Without density and gravity (a single-phase solver) the error names the condition.
    try {
        p_rgh.correct_boundary(BcContext{});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("prghPressure needs the density and gravity"), std::string::npos) << e.what();
    }
}

TEST(VofBoundaryConditions, PrghTotalPressureTakesTheDynamicHeadOnInflowOnly) {
    const PolyMesh m = channel(2);
    auto p_rgh = field_with<scalar>(m, "p_rgh", std::vector<scalar>(4, 0.0), 0, "type prghTotalPressure; p0 uniform 50;");
    std::vector<Vec3> u(4, Vec3{2, 0, 0});
    auto U = calculated_field<Vec3>("U", m, u);
    auto rho = calculated_field<scalar>("rho", m, std::vector<scalar>(4, 10.0));
    std::vector<scalar> ghf(static_cast<std::size_t>(m.n_faces()), 0.5);
    std::vector<scalar> phi(static_cast<std::size_t>(m.n_faces()), 0.0);
    const Patch& in = m.patches()[0];
    phi[static_cast<std::size_t>(in.start)] = -1;     // inflow
    phi[static_cast<std::size_t>(in.start) + 1] = 1;  // outflow
    BcContext ctx;
    ctx.rho = &rho;
    ctx.ghf = ghf;
    ctx.flux = phi;
    ctx.U = &U;
    p_rgh.correct_boundary(ctx);
    EXPECT_DOUBLE_EQ(p_rgh.boundary(0).values()[0], 50 - 0.5 * 10 * 4 - 10 * 0.5);
    EXPECT_DOUBLE_EQ(p_rgh.boundary(0).values()[1], 50 - 10 * 0.5);
}

TEST(VofBoundaryConditions, VariableHeightFlowRateBoundsTheInflowingFraction) {
    const PolyMesh m = channel(4);
    std::vector<scalar> a{-0.1, 0.3, 0.5, 0.7, 1.2, 0.4, 0.4, 0.4, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
    auto alpha = field_with<scalar>(m, "alpha.water", a, 0, "type variableHeightFlowRate; lowerBound 0.35; upperBound 0.9; value uniform 0;");
    std::vector<scalar> phi(static_cast<std::size_t>(m.n_faces()), 0.0);
    const Patch& in = m.patches()[0];
    for (label i = 0; i < in.size; ++i) phi[static_cast<std::size_t>(in.start + i)] = i < 3 ? -1.0 : 1.0;  // the last face: outflow
    alpha.correct_boundary(BcContext{0, 0, phi});
    const auto own = m.owner();
    const auto& bc = alpha.boundary(0);
    for (std::size_t i = 0; i < bc.size(); ++i) {
        const scalar c = a[static_cast<std::size_t>(own[static_cast<std::size_t>(in.start) + i])];
        const scalar expected = i == 3 ? c : c < 0.35 ? 0.0 : c > 0.9 ? 1.0 : c;
        EXPECT_DOUBLE_EQ(bc.values()[i], expected) << "face " << i;
    }
}

TEST(VofBoundaryConditions, VariableHeightFlowRateInletCarriesTheFlowRateThroughTheWater) {
    const PolyMesh m = channel(8);
    auto alpha = field_with<scalar>(m, "alpha.water", water_below(m, 0.5), 0, "type zeroGradient;");
    auto U = field_with<Vec3>(m, "U", std::vector<Vec3>(64), 0,
                              "type variableHeightFlowRateInletVelocity; flowRate 0.02; alpha alpha.water; value uniform (0 0 0);");
    BcContext ctx;
    ctx.scalar_field = [&](const std::string& n) -> const VolField<scalar>* { return n == "alpha.water" ? &alpha : nullptr; };
    U.correct_boundary(ctx);
    const Patch& in = m.patches()[0];
    scalar Q = 0;
    for (std::size_t i = 0; i < U.boundary(0).size(); ++i) {
        const auto f = static_cast<std::size_t>(in.start) + i;
        Q -= dot(m.face_areas()[f], U.boundary(0).values()[i]);
        if (m.face_centres()[f][1] > 0.5) {
            EXPECT_EQ(mag(U.boundary(0).values()[i]), 0.0);  // the air part carries nothing
        }
    }
    EXPECT_NEAR(Q, 0.02, 1e-15);
    // A context without the named field: the error names the key.
    ctx.scalar_field = [](const std::string&) -> const VolField<scalar>* { return nullptr; };
    EXPECT_THROW(U.correct_boundary(ctx), InputError);
}

TEST(VofBoundaryConditions, OutletPhaseMeanVelocityHoldsTheWaterMeanAtUmean) {
    const PolyMesh m = channel(8);
    auto alpha = field_with<scalar>(m, "alpha.water", water_below(m, 0.6), 1, "type zeroGradient;");
    for (const scalar u_cells : {0.3, 1.7}) {  // the cells' mean below and above Umean: both branches
        std::vector<Vec3> u(64);
        for (std::size_t c = 0; c < u.size(); ++c) u[c] = Vec3{u_cells * (1 + 0.3 * m.cell_centres()[c][1]), 0.1, 0};
        auto U = field_with<Vec3>(m, "U", u, 1, "type outletPhaseMeanVelocity; Umean 1; alpha alpha.water; value uniform (0 0 0);");
        BcContext ctx;
        ctx.scalar_field = [&](const std::string& n) -> const VolField<scalar>* { return n == "alpha.water" ? &alpha : nullptr; };
        U.correct_boundary(ctx);
        const Patch& out = m.patches()[1];
        scalar flux = 0, wetted = 0;
        for (std::size_t i = 0; i < U.boundary(1).size(); ++i) {
            const auto f = static_cast<std::size_t>(out.start) + i;
            const scalar a = alpha.boundary(1).values()[i];
            flux += a * dot(m.face_areas()[f], U.boundary(1).values()[i]);
            wetted += a * m.face_mag_areas()[f];
        }
        EXPECT_NEAR(flux / wetted, 1.0, 1e-12) << "cells' velocity " << u_cells;
        // The implicit coefficients reproduce the face values.
        const auto vc = U.boundary(1).value_coeffs();
        const auto own = m.owner();
        for (std::size_t i = 0; i < U.boundary(1).size(); ++i) {
            const Vec3 c = u[static_cast<std::size_t>(own[static_cast<std::size_t>(out.start) + i])];
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(vc.internal[i][k] * c[k] + vc.boundary[i][k], U.boundary(1).values()[i][k], 1e-12);
        }
    }
}

TEST(VofBoundaryConditions, ContactAngleTurnsTheInterfaceNormalAtTheWall) {
    // A vertical interface (water left of x = 0.5) meets the bottom and top walls at 90 degrees;
    // the wall condition turns the face normal there to theta0 = 60 degrees.
    const PolyMesh m = channel(10);
    std::vector<scalar> a(100);
    for (std::size_t c = 0; c < a.size(); ++c) a[c] = m.cell_centres()[c][0] < 0.5 ? 1.0 : 0.0;
    auto alpha = field_with<scalar>(m, "alpha.water", a, 2, "type constantAlphaContactAngle; theta0 60; limit none; value uniform 0;");
    const Dict schemes = parse_dictionary(R"(
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
)", "fvSchemes");
    RunControl rc;
    rc.delta_t = 0.01;
    rc.end_time = 1;
    const Time time(rc, 0);
    const FvContext fv(m, schemes, time);
    InterfaceProperties interface(fv, 0.07, 1);
    interface.correct(alpha);
    const Patch& walls = m.patches()[2];
    int turned = 0;
    for (label i = 0; i < walls.size; ++i) {
        const auto f = static_cast<std::size_t>(walls.start + i);
        const Vec3 x = m.face_centres()[f];
        if (std::abs(x[0] - 0.45) > 1e-9 && std::abs(x[0] - 0.55) > 1e-9) continue;  // the faces beside the interface
        // nHatf / |S_f| = n_hat . n_wall = cos(theta0), to within deltaN.
        EXPECT_NEAR(interface.nHatf()[f] / m.face_mag_areas()[f], std::cos(60 * std::numbers::pi / 180), 1e-6) << "face at x = " << x[0];
        ++turned;
    }
    EXPECT_EQ(turned, 4);
    // The wall's gradient follows the turned normal: (n_wall . nHat) |grad alpha| is not zero
    // where the interface meets the wall, so the wall's face values differ from the cells'.
    const auto sn = alpha.boundary(2).sn_grad(alpha.cells());
    EXPECT_GT(*std::max_element(sn.begin(), sn.end(), [](scalar p, scalar q) { return std::abs(p) < std::abs(q); }), 0.1);
}

TEST(VofBoundaryConditions, ContactAngleRejectsAnAngleOutsideZeroTo180) {
    const PolyMesh m = channel(2);
    EXPECT_THROW(field_with<scalar>(m, "alpha.water", std::vector<scalar>(4, 0.0), 2, "type constantAlphaContactAngle; theta0 190; limit none;"), InputError);
    EXPECT_THROW(field_with<scalar>(m, "alpha.water", std::vector<scalar>(4, 0.0), 2, "type constantAlphaContactAngle; theta0 45; limit gradients;"), InputError);
}

TEST(VofBoundaryConditions, MixedBlendsValueAndGradientAndRejectsFractionsOutsideZeroToOne) {
    const PolyMesh m = channel(2);  // cells 0.5 wide: deltaCoeffs 4 on the inlet
    auto f = field_with<scalar>(m, "s", std::vector<scalar>{1, 2, 3, 4}, 0, "type mixed; refValue uniform 10; refGradient uniform 8; valueFraction uniform 0.25;");
    f.correct_boundary();
    const auto own = m.owner();
    const auto& bc = f.boundary(0);
    for (std::size_t i = 0; i < bc.size(); ++i) {
        const scalar c = f.cells()[static_cast<std::size_t>(own[static_cast<std::size_t>(m.patches()[0].start) + i])];
        EXPECT_DOUBLE_EQ(bc.values()[i], 0.25 * 10 + 0.75 * (c + 8.0 / 4));
        const auto vc = bc.value_coeffs();
        EXPECT_DOUBLE_EQ(vc.internal[i] * c + vc.boundary[i], bc.values()[i]);
        const auto gc = bc.gradient_coeffs();
        EXPECT_DOUBLE_EQ(gc.internal[i] * c + gc.boundary[i], 0.25 * 4 * (10 - c) + 0.75 * 8);
    }
    EXPECT_THROW(field_with<scalar>(m, "s", std::vector<scalar>(4, 0.0), 0, "type mixed; refValue uniform 1; refGradient uniform 0; valueFraction uniform 1.5;"), InputError);
}
