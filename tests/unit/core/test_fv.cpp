// The finite-volume layer: schemes from fvSchemes, fvm/fvc operators, FvMatrix (A, H, flux),
// pressure-velocity controls. Exactness on linear fields is the contract of each second-order
// scheme; error texts are part of the contract too.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "froude/core/algorithms/pimple_control.hpp"
#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/symmetry.hpp"
#include "froude/core/field/calculated_field.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/output/function_objects.hpp"
#include "test_helpers.hpp"

using namespace froude;
using froude::test::error_of;

namespace {

/// n x n x 1 cells on the unit square (2-D: front and back empty).
PolyMesh square(int n) {
    const std::string N = std::to_string(n);
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + N + " " + N + R"( 1) simpleGrading (1 1 1) );
boundary (
    sides { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
)", "blockMeshDict"));
}

/// The square with its points moved randomly by up to 30% of a cell, except the boundary points
/// and the first row inside (the boundary cells stay rectangles, so boundary faces are orthogonal):
/// skewed and non-orthogonal interior cells.
PolyMesh distorted_square(int n) {
    PolyMesh m = square(n);
    std::vector<Vec3> pts(m.points().begin(), m.points().end());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.3 / n, 0.3 / n);
    for (auto& p : pts) {
        const double inner = 1.5 / n;
        if (p[0] > inner && p[0] < 1 - inner && p[1] > inner && p[1] < 1 - inner) {
            const double dx = u(rng), dy = u(rng);
            p[0] += dx;
            p[1] += dy;
        }
    }
    // Move the front and back points together so that the cells stay prisms in z.
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (pts[i][2] > 0.05) {
            for (std::size_t j = 0; j < pts.size(); ++j) {
                const Vec3& q = m.points()[j];
                if (q[2] < 0.05 && std::abs(q[0] - m.points()[i][0]) < 1e-12 && std::abs(q[1] - m.points()[i][1]) < 1e-12) {
                    pts[i][0] = pts[j][0];
                    pts[i][1] = pts[j][1];
                }
            }
        }
    }
    std::vector<label> off(m.face_offsets().begin(), m.face_offsets().end());
    std::vector<label> fp(m.face_point_labels().begin(), m.face_point_labels().end());
    std::vector<label> own(m.owner().begin(), m.owner().end()), nei(m.neighbour().begin(), m.neighbour().end());
    return PolyMesh(std::move(pts), std::move(off), std::move(fp), std::move(own), std::move(nei), m.patches());
}

const Dict& bc_dict(const char* type) {
    static std::map<std::string, Dict> dicts;
    auto it = dicts.find(type);
    if (it == dicts.end()) it = dicts.emplace(type, parse_dictionary(std::string("type ") + type + "; value uniform 0;", "bc")).first;
    return it->second;
}

/// phi = a . x + b in cells; on boundary faces a fixedValue with the exact face values.
VolField<scalar> linear_field(const PolyMesh& m, const Vec3& a, scalar b, const std::string& name = "T") {
    std::vector<scalar> cells(static_cast<std::size_t>(m.n_cells()));
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = dot(a, m.cell_centres()[c]) + b;
    VolField<scalar>::Boundary bcs;
    for (std::size_t p = 0; p < m.patches().size(); ++p) {
        const Patch& patch = m.patches()[p];
        if (patch.type == "empty") {
            bcs.push_back(std::make_unique<Empty<scalar>>(m, static_cast<label>(p), bc_dict("empty"), cells));
            continue;
        }
        auto bc = std::make_unique<FixedValue<scalar>>(m, static_cast<label>(p), bc_dict("fixedValue"), cells);
        std::vector<scalar> v(static_cast<std::size_t>(patch.size));
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = dot(a, m.face_centres()[static_cast<std::size_t>(patch.start) + i]) + b;
        bc->restore_values(v);
        bcs.push_back(std::move(bc));
    }
    return VolField<scalar>(name, m, {}, std::move(cells), std::move(bcs));
}

Dict schemes(const std::string& body) { return parse_dictionary(body, "system/fvSchemes"); }

const char* kLinearSchemes = R"(
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; ls leastSquares; }
divSchemes { default none; div(phi,T) Gauss linear; up Gauss upwind; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
)";

struct Discretisation {
    explicit Discretisation(PolyMesh m, const std::string& s = kLinearSchemes) : mesh(std::move(m)), dict(schemes(s)), time(control(), 0), fv(mesh, dict, time) {}
    static RunControl control() {
        RunControl rc;
        rc.delta_t = 0.1;
        rc.end_time = 1;
        return rc;
    }
    PolyMesh mesh;
    Dict dict;
    Time time;
    FvContext fv;
};

/// max over cells of |A psi + boundary - b| / V for the matrix's own psi, per component 0.
std::vector<scalar> residual_per_volume(const FvMatrix<scalar>& m) {
    const PolyMesh& mesh = m.fv().mesh();
    const auto x = m.psi().cells();
    std::vector<scalar> Ax(x.size());
    m.matrix().multiply(x, Ax);
    std::vector<scalar> r(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = Ax[i] - m.source()[i];
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
        for (std::size_t i = 0; i < m.internal_coeffs()[p].size(); ++i) {
            const auto c = static_cast<std::size_t>(mesh.owner()[start + i]);
            r[c] += m.internal_coeffs()[p][i] * x[c] - m.boundary_coeffs()[p][i];
        }
    }
    for (std::size_t i = 0; i < r.size(); ++i) r[i] /= mesh.cell_volumes()[i];
    return r;
}

}  // namespace

TEST(FvSchemes, LooksUpKeyThenDefaultAndReportsMissingTerms) {
    Discretisation s(square(2));
    EXPECT_EQ(s.fv.schemes().lookup(SchemeSection::div, "div(phi,T)").tokens()[1].text, "linear");
    EXPECT_EQ(s.fv.schemes().lookup(SchemeSection::grad, "grad(p)").tokens()[0].text, "Gauss");
    const std::string e = error_of([&] { s.fv.schemes().lookup(SchemeSection::div, "div(phi,U)"); });
    EXPECT_NE(e.find("no scheme for 'div(phi,U)' in divSchemes"), std::string::npos) << e;
    EXPECT_NE(e.find("the default is none"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'div(phi,T)'"), std::string::npos) << e;
}

TEST(FvSchemes, UnknownSchemeNamesTheWordListsChoicesAndSuggests) {
    Discretisation s(square(2), "gradSchemes { default Gauss lnear; } interpolationSchemes { default linear; }");
    const auto T = linear_field(s.mesh, {1, 0, 0}, 0);
    const std::string e = error_of([&] { fvc::grad(s.fv, T, "grad(T)"); });
    EXPECT_NE(e.find("system/fvSchemes:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown interpolation scheme 'lnear'"), std::string::npos) << e;
    EXPECT_NE(e.find("linearUpwind"), std::string::npos) << e;  // the valid names are listed
    EXPECT_NE(e.find("did you mean 'linear'"), std::string::npos) << e;
}

TEST(FvSchemes, UpwindWithoutFluxAndBadLimiterCoefficientAreErrors) {
    Discretisation s(square(2), "gradSchemes { default Gauss upwind; } divSchemes { default Gauss limitedLinear 2; }");
    const auto T = linear_field(s.mesh, {1, 0, 0}, 0);
    EXPECT_NE(error_of([&] { fvc::grad(s.fv, T, "grad(T)"); }).find("needs a face flux"), std::string::npos);
    SurfaceField<scalar> phi("phi", s.mesh, {}, std::vector<scalar>(static_cast<std::size_t>(s.mesh.n_faces()), 1.0));
    auto T2 = linear_field(s.mesh, {1, 0, 0}, 0);
    EXPECT_NE(error_of([&] { fvm::div(s.fv, phi, T2, "div(phi,T)"); }).find("between 0 and 1"), std::string::npos);
}

TEST(Interpolation, LinearAndUpwindWeights) {
    Discretisation s(square(3));
    const auto T = linear_field(s.mesh, {2, -1, 0}, 3);
    const auto f = fvc::interpolate(s.fv, T, "interpolate(T)");
    for (label i = 0; i < s.mesh.n_faces(); ++i) {
        const Patch* p = nullptr;
        for (const auto& q : s.mesh.patches())
            if (i >= q.start && i < q.start + q.size) p = &q;
        if (p && p->type == "empty") continue;
        EXPECT_NEAR(f[static_cast<std::size_t>(i)], dot(Vec3{2, -1, 0}, s.mesh.face_centres()[static_cast<std::size_t>(i)]) + 3, 1e-12);
    }
    std::vector<scalar> flux(static_cast<std::size_t>(s.mesh.n_faces()), 0.0);
    flux[0] = 1;
    flux[1] = -1;
    const auto up = s.fv.convection_scheme<scalar>("up", flux, nullptr);
    const auto w = up->weights(T);
    EXPECT_EQ(w[0], 1.0);
    EXPECT_EQ(w[1], 0.0);
}

TEST(Interpolation, SkewCorrectedLinearIsExactForLinearFieldsOnADistortedMeshLinearIsNot) {
    // Linear interpolation is exact where the line between the centres crosses the face; on a
    // skewed mesh that is not the face centre. The skew correction moves the value there.
    std::string schemes_text = kLinearSchemes;
    const std::string plain_entry = "interpolationSchemes { default linear; }";
    schemes_text.replace(schemes_text.find(plain_entry), plain_entry.size(), "interpolationSchemes { default linear; skew skewCorrected linear; }");
    Discretisation s(distorted_square(8), schemes_text);
    const Vec3 a{2, -1, 0};
    const auto T = linear_field(s.mesh, a, 3);
    const auto plain = fvc::interpolate(s.fv, T, "interpolate(T)");
    const auto skew = fvc::interpolate(s.fv, T, "skew");
    scalar plain_error = 0, skew_error = 0;
    for (label f = 0; f < s.mesh.n_internal_faces(); ++f) {
        const scalar exact = dot(a, s.mesh.face_centres()[static_cast<std::size_t>(f)]) + 3;
        plain_error = std::max(plain_error, std::abs(plain[static_cast<std::size_t>(f)] - exact));
        skew_error = std::max(skew_error, std::abs(skew[static_cast<std::size_t>(f)] - exact));
    }
    EXPECT_GT(plain_error, 1e-3);
    EXPECT_LT(skew_error, 1e-12);
    // On the uniform mesh the correction vectors vanish.
    Discretisation u(square(4));
    for (const Vec3& k : u.fv.skew_correction_vectors()) EXPECT_LT(mag(k), 1e-15);
}

TEST(Grad, GaussLinearIsExactForLinearFieldsOnAUniformMesh) {
    Discretisation s(square(4));
    const auto T = linear_field(s.mesh, {2, 3, 0}, 1);
    for (const auto& g : fvc::grad(s.fv, T, "grad(T)")) {
        EXPECT_NEAR(g[0], 2, 1e-10);
        EXPECT_NEAR(g[1], 3, 1e-10);
        EXPECT_NEAR(g[2], 0, 1e-10);
    }
}

TEST(Grad, LeastSquaresIsExactForLinearFieldsOnADistortedMesh) {
    Discretisation s(distorted_square(6));
    const auto T = linear_field(s.mesh, {2, 3, 0}, 1);
    scalar gauss_error = 0;
    for (const auto& g : fvc::grad(s.fv, T, "ls")) {
        EXPECT_NEAR(g[0], 2, 1e-10);
        EXPECT_NEAR(g[1], 3, 1e-10);
    }
    for (const auto& g : fvc::grad(s.fv, T, "grad(T)")) gauss_error = std::max(gauss_error, std::abs(g[0] - 2) + std::abs(g[1] - 3));
    EXPECT_GT(gauss_error, 1e-3);  // the mesh really is distorted: Gauss linear is not exact on it
}

TEST(Laplacian, RecoversALinearFieldOnADistortedMeshWithCorrection) {
    // laplacian(T) = 0 with the exact boundary values: the solution is the linear field itself when
    // the non-orthogonal correction uses an exact gradient (leastSquares), after a few correctors.
    Discretisation s(distorted_square(6), std::string(kLinearSchemes).replace(std::string(kLinearSchemes).find("default Gauss linear;"),
                                                                     std::string("default Gauss linear;").size(), "default leastSquares;"));
    auto T = linear_field(s.mesh, {2, 3, 0}, 1);
    const auto exact = std::vector<scalar>(T.cells().begin(), T.cells().end());
    for (auto& v : T.cells()) v = 0;
    const auto solvers = parse_dictionary("T { solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0; }", "fvSolution");
    for (int k = 0; k < 30; ++k) {
        auto eq = fvm::laplacian(s.fv, 1.0, T, "laplacian(T)");
        eq.solve(SolverControls::from_dict(solvers, "T"));
    }
    for (std::size_t c = 0; c < exact.size(); ++c) EXPECT_NEAR(T.cells()[c], exact[c], 1e-8);
}

TEST(Laplacian, ResidualOfTheExactLinearFieldVanishes) {
    Discretisation s(square(5));
    auto T = linear_field(s.mesh, {2, 3, 0}, 1);
    const auto eq = fvm::laplacian(s.fv, 0.5, T, "laplacian(T)");
    for (scalar r : residual_per_volume(eq)) EXPECT_NEAR(r, 0, 1e-9);
}

TEST(Convection, LinearSchemeGivesUDotGradTForAUniformFlow) {
    // div(phi T) = U . grad T for uniform U; exact for a linear T with linear interpolation.
    Discretisation s(square(5));
    auto T = linear_field(s.mesh, {2, 3, 0}, 1);
    const Vec3 U{0.7, -0.4, 0};
    std::vector<scalar> flux(static_cast<std::size_t>(s.mesh.n_faces()));
    for (std::size_t f = 0; f < flux.size(); ++f) flux[f] = dot(U, s.mesh.face_areas()[f]);
    for (const auto& p : s.mesh.patches())
        if (p.type == "empty") std::fill(flux.begin() + p.start, flux.begin() + p.start + p.size, 0.0);
    SurfaceField<scalar> phi("phi", s.mesh, {}, flux);
    const auto eq = fvm::div(s.fv, phi, T, "div(phi,T)");
    for (scalar r : residual_per_volume(eq)) EXPECT_NEAR(r, dot(U, Vec3{2, 3, 0}), 1e-9);
}

TEST(Ddt, BackwardCoefficientsForAVariableStepAndEulerOnTheFirstStep) {
    Discretisation s(square(2), "ddtSchemes { default backward; }");
    const DdtScheme& b = s.fv.ddt_scheme("ddt(T)");
    s.time.advance();                 // dt0 = 0.1
    s.time.set_delta_t(0.12);         // dt = 0.12
    s.time.advance();
    const auto c = b.coefficients(s.time, 2);
    const double dt = 0.12, dt0 = 0.1;
    EXPECT_NEAR(c[0], 1 + dt / (dt + dt0), 1e-14);
    EXPECT_NEAR(c[2], dt * dt / (dt0 * (dt + dt0)), 1e-14);
    EXPECT_NEAR(c[1], c[0] + c[2], 1e-14);
    const auto first = b.coefficients(s.time, 1);
    EXPECT_EQ(first, (std::array<scalar, 3>{1, 1, 0}));
}

TEST(Ddt, CrankNicolsonEulerFirstThenOffCentredWithTheKeptDerivative) {
    // phi^n = n^2 dt^2: the first step is Euler (r dt = 1, no old derivative); the second takes
    // ddt0 = (phi^1 - phi^0)/dt0 (r0 dt0 = 1); from the third, r dt = r0 dt0 = 1 + psi and
    // ddt0 = r0 (phi0 - phi00) - psi ddt0.
    Discretisation s(square(2), "ddtSchemes { default CrankNicolson 0.9; }");
    const auto* cn = dynamic_cast<const CrankNicolson*>(&s.fv.ddt_scheme("ddt(T)"));
    ASSERT_NE(cn, nullptr);
    EXPECT_DOUBLE_EQ(cn->psi(), 0.9);
    const double dt = 0.1, psi = 0.9;
    auto value = [&](int n) { return std::vector<scalar>{n * n * dt * dt}; };
    s.time.advance();  // step 1
    EXPECT_DOUBLE_EQ(cn->coefficient("q", s.time), 1.0);
    EXPECT_DOUBLE_EQ(cn->old_derivative("q", s.time, value(0), value(0))[0], 0.0);
    s.time.advance();  // step 2
    EXPECT_DOUBLE_EQ(cn->coefficient("q", s.time), 1 + psi);
    double expected = (value(1)[0] - value(0)[0]) / dt;
    EXPECT_NEAR(cn->old_derivative("q", s.time, value(1), value(0))[0], expected, 1e-14);
    EXPECT_NEAR(cn->old_derivative("q", s.time, value(7), value(3))[0], expected, 1e-14);  // once per step
    s.time.advance();  // step 3
    expected = (1 + psi) / dt * (value(2)[0] - value(1)[0]) - psi * expected;
    EXPECT_NEAR(cn->old_derivative("q", s.time, value(2), value(1))[0], expected, 1e-14);
    // The restart state carries the derivative and continues off-centred at once.
    const auto state = cn->state();
    ASSERT_EQ(state.count("q"), 1u);
    Discretisation r(square(2), "ddtSchemes { default CrankNicolson 0.9; }");
    const auto* cn2 = dynamic_cast<const CrankNicolson*>(&r.fv.ddt_scheme("ddt(T)"));
    {
        auto st = r.time.state();
        st[0] = 3;
        st[1] = st[2] = dt;
        r.time.restore(st);
    }
    cn2->restore("q", state.at("q"), r.time);
    r.time.advance();  // step 4 of the continued run
    s.time.advance();
    EXPECT_DOUBLE_EQ(cn2->coefficient("q", r.time), 1 + psi);
    EXPECT_DOUBLE_EQ(cn2->old_derivative("q", r.time, value(3), value(2))[0], cn->old_derivative("q", s.time, value(3), value(2))[0]);
    const std::string e = error_of([] { Discretisation bad(square(2), "ddtSchemes { default CrankNicolson 1.5; }"); bad.fv.ddt_scheme("ddt(T)"); });
    EXPECT_NE(e.find("between 0 (Euler) and 1"), std::string::npos) << e;
}

TEST(Ddt, CrankNicolsonOpenFOAMv1912VariantUpdatesAtEveryUse) {
    // `CrankNicolsonVariant OpenFOAM-v1912;`: from the second step the recurrence runs at every
    // call, and a flux's first update sees no old-old level (zero, less psi times the zero start).
    Discretisation s(square(2), "ddtSchemes { default CrankNicolson 0.9; CrankNicolsonVariant OpenFOAM-v1912; }");
    const auto* cn = dynamic_cast<const CrankNicolson*>(&s.fv.ddt_scheme("ddt(T)"));
    ASSERT_NE(cn, nullptr);
    EXPECT_EQ(cn->variant(), CrankNicolsonVariant::openfoam_v1912);
    const double dt = 0.1, psi = 0.9;
    auto value = [&](int n) { return std::vector<scalar>{n * n * dt * dt}; };
    s.time.advance();  // step 1: created, not updated however often asked for
    EXPECT_DOUBLE_EQ(cn->old_derivative("q", s.time, value(0), value(0))[0], 0.0);
    EXPECT_DOUBLE_EQ(cn->old_derivative("q", s.time, value(5), value(0))[0], 0.0);
    EXPECT_DOUBLE_EQ(cn->old_derivative("flux", s.time, value(0), value(0), OldOldLevel::made_on_first_use)[0], 0.0);
    s.time.advance();  // step 2
    double expected = (value(1)[0] - value(0)[0]) / dt;
    EXPECT_NEAR(cn->old_derivative("q", s.time, value(1), value(0))[0], expected, 1e-14);
    expected = (value(1)[0] - value(0)[0]) / dt - psi * expected;  // the same step, asked again
    EXPECT_NEAR(cn->old_derivative("q", s.time, value(1), value(0))[0], expected, 1e-14);
    EXPECT_DOUBLE_EQ(cn->old_derivative("flux", s.time, value(1), value(0), OldOldLevel::made_on_first_use)[0], 0.0);
    s.time.advance();  // step 3: the flux's old-old level exists now
    EXPECT_NEAR(cn->old_derivative("flux", s.time, value(2), value(1), OldOldLevel::made_on_first_use)[0], (1 + psi) / dt * (value(2)[0] - value(1)[0]), 1e-14);
    const std::string e = error_of([] {
        Discretisation bad(square(2), "ddtSchemes { default CrankNicolson 0.9; CrankNicolsonVariant v1912; }");
        bad.fv.ddt_scheme("ddt(T)");
    });
    EXPECT_NE(e.find("OpenFOAM-v1912"), std::string::npos) << e;
}

TEST(FvMatrix, H1IsMinusTheOffDiagonalRowSumPerVolume) {
    Discretisation s(square(3));
    auto T = linear_field(s.mesh, Vec3(1, 2, 0), 0.5);
    const auto m = fvm::laplacian(s.fv, 2.0, T, "laplacian(T)");
    const auto h1 = m.H1();
    const auto& A = m.matrix();
    const auto ro = A.pattern().row_offsets();
    for (label i = 0; i < A.n_rows(); ++i) {
        scalar off = 0;
        for (label k = ro[static_cast<std::size_t>(i)]; k < ro[static_cast<std::size_t>(i) + 1]; ++k) {
            if (A.pattern().columns()[static_cast<std::size_t>(k)] != i) off += A.values()[static_cast<std::size_t>(k)];
        }
        EXPECT_NEAR(h1[static_cast<std::size_t>(i)], -off / s.mesh.cell_volumes()[static_cast<std::size_t>(i)], 1e-12);
    }
}

TEST(PimpleLoop, ResidualControlStopsAfterOneFinalIterationAsPimpleFoam) {
    const PolyMesh m = square(2);
    const Dict d = parse_dictionary("PIMPLE { nOuterCorrectors 10; residualControl { p { tolerance 1e-3; relTol 0; } "
                                    "\"U.*\" { tolerance 0; relTol 0.1; } } }",
                                    "system/fvSolution");
    const PimpleControl c(d, m);
    PimpleLoop loop(c);
    std::vector<std::string> log;
    auto say = [&](const std::string& line) { log.push_back(line); };
    StepResidualHistory r;
    int iterations = 0;
    std::vector<bool> finals;
    // Latest initial residuals fall by 10 per outer iteration: p 1, 0.1, ..., U 1, 0.1, ...
    while (loop.next(r, say)) {
        ++iterations;
        finals.push_back(loop.final());
        const scalar latest = std::pow(10.0, -iterations);
        r["p"] = StepResiduals{1.0, latest};
        r["U"] = StepResiduals{1.0, latest};
        ASSERT_LT(iterations, 20);
    }
    // Checked from iteration 2; p's latest residual is below 1e-3 only after 4 iterations (1e-4;
    // 1e-3 itself is not below), and U's relTol holds by then: iteration 5 runs as the final one
    // and the loop ends before a sixth.
    EXPECT_EQ(iterations, 5);
    EXPECT_EQ(finals, (std::vector<bool>{false, false, false, false, true}));
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.back(), "PIMPLE: converged in 5 iterations");
    EXPECT_EQ(log.front(), "PIMPLE: iteration 1");
    // Without convergence: nOuterCorrectors iterations, the last one final, and the message.
    const Dict d2 = parse_dictionary("PIMPLE { nOuterCorrectors 3; residualControl { p { tolerance 1e-30; relTol 0; } } }", "system/fvSolution");
    const PimpleControl c2(d2, m);
    PimpleLoop loop2(c2);
    log.clear();
    finals.clear();
    r = {{"p", StepResiduals{1.0, 0.5}}};
    while (loop2.next(r, say)) finals.push_back(loop2.final());
    EXPECT_EQ(finals, (std::vector<bool>{false, false, true}));
    EXPECT_EQ(log.back(), "PIMPLE: not converged within 3 iterations");
    EXPECT_NE(c.banner().find("PIMPLE: max iterations = 10"), std::string::npos) << c.banner();
}

TEST(FvMatrix, AAndHSplitTheResidualEvenWithPerComponentBoundaryCoefficients) {
    // A psi - H = (M psi - b) / V component by component, where the boundary part of M differs per
    // component (a symmetry plane): OpenFOAM's contract that makes U = H/A - grad(p)/A consistent.
    PolyMesh m = square(4);
    const Dict schemes_dict = schemes(kLinearSchemes);
    Time time(Discretisation::control(), 0);
    FvContext fv(m, schemes_dict, time);
    std::vector<Vec3> cells(static_cast<std::size_t>(m.n_cells()));
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = {std::sin(3.0 * c), std::cos(2.0 * c), 0};
    VolField<Vec3>::Boundary bcs;
    for (std::size_t p = 0; p < m.patches().size(); ++p) {
        if (m.patches()[p].type == "empty") bcs.push_back(std::make_unique<Empty<Vec3>>(m, static_cast<label>(p), bc_dict("empty"), cells));
        else bcs.push_back(std::make_unique<Symmetry<Vec3>>(m, static_cast<label>(p), bc_dict("symmetry"), cells));
    }
    VolField<Vec3> U("U", m, {}, cells, std::move(bcs));
    U.correct_boundary();
    U.store_old_time(1);
    const auto eq = fvm::ddt(fv, U, "ddt(U)") - fvm::laplacian(fv, 0.3, U, "laplacian(U)");
    const auto A = eq.A();
    const auto H = eq.H();
    std::vector<scalar> x(cells.size()), Mx(cells.size());
    for (int c = 0; c < 2; ++c) {
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = U.cells()[i][c];
        eq.matrix().multiply(x, Mx);
        for (std::size_t p = 0; p < m.patches().size(); ++p) {
            const auto start = static_cast<std::size_t>(m.patches()[p].start);
            for (std::size_t i = 0; i < eq.internal_coeffs()[p].size(); ++i) {
                const auto cell = static_cast<std::size_t>(m.owner()[start + i]);
                Mx[cell] += eq.internal_coeffs()[p][i][c] * x[cell] - eq.boundary_coeffs()[p][i][c];
            }
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
            const scalar V = m.cell_volumes()[i];
            EXPECT_NEAR(A[i] * x[i] - H[i][c], (Mx[i] - eq.source()[i][c]) / V, 1e-9 * (1 + std::abs(A[i])));
        }
    }
}

TEST(PimpleControl, ReadsOpenFoamKeysAndRequiresAPressureReferenceWhenTheLevelIsFree) {
    const PolyMesh m = square(2);
    const Dict d = parse_dictionary("PIMPLE { nOuterCorrectors 2; nCorrectors 3; momentumPredictor off; }"
                                    "relaxationFactors { equations { U 0.7; \".*Final\" 1; } fields { p 0.3; } }",
                                    "system/fvSolution");
    const PimpleControl c(d, m);
    EXPECT_EQ(c.mode(), CouplingMode::pimple);
    EXPECT_EQ(c.n_outer(), 2);
    EXPECT_EQ(c.n_correctors(), 3);
    EXPECT_FALSE(c.momentum_predictor());
    EXPECT_EQ(c.equation_relaxation("U", false), 0.7);
    EXPECT_EQ(c.equation_relaxation("U", true), 1.0);
    EXPECT_EQ(c.field_relaxation("p", false), 0.3);
    EXPECT_FALSE(c.field_relaxation("U", false).has_value());
    const std::string e = error_of([&] { c.pressure_reference(true); });
    EXPECT_NE(e.find("singular"), std::string::npos) << e;
    EXPECT_NE(e.find("pRefCell"), std::string::npos) << e;
    EXPECT_EQ(c.pressure_reference(false).first, -1);
}

TEST(FvMatrix, RelaxMakesTheDiagonalDominantDividesByAlphaAndCompensatesTheSource) {
    // OpenFOAM's fvMatrix::relax: D' = max(|D|, sum|a_nb|) / alpha, source += (D' - D) psi, so
    // the relaxed equation has the same solution at convergence (psi unchanged).
    Discretisation s(square(3));
    auto T = linear_field(s.mesh, {1, 2, 0}, 3);
    auto eq = fvm::laplacian(s.fv, 1.0, T, "laplacian(T)");
    eq.negate();  // positive diagonal, as a diffusion term on the left-hand side
    const auto before_diag = [&] {
        std::vector<scalar> d;
        for (label c = 0; c < s.mesh.n_cells(); ++c) d.push_back(eq.matrix().diag(c));
        return d;
    }();
    const std::vector<scalar> before_source = eq.source();
    const auto r0 = residual_per_volume(eq);
    eq.relax(0.5);
    const auto r1 = residual_per_volume(eq);
    for (label c = 0; c < s.mesh.n_cells(); ++c) {
        const auto i = static_cast<std::size_t>(c);
        EXPECT_GT(eq.matrix().diag(c), before_diag[i]);                       // strengthened
        EXPECT_NEAR(r1[i], r0[i], 1e-9 * (1 + std::abs(r0[i])));                // same residual for the current psi
        EXPECT_NE(eq.source()[i], before_source[i]);
    }
}

TEST(Time, RestoreContinuesTheStepCounterAndStepSizes) {
    RunControl rc;
    rc.delta_t = 0.1;
    rc.end_time = 10;
    rc.write_control = WriteControl::timeStep;
    rc.write_interval = 3;
    Time t(rc, 1.0);
    ASSERT_TRUE(t.restore(std::vector<double>{7, 0.25, 0.2, 1.0, 0.0, 0}));
    ASSERT_TRUE(t.advance());
    EXPECT_DOUBLE_EQ(t.value(), 1.25);
    EXPECT_DOUBLE_EQ(t.delta_t0(), 0.25);  // the step that reached the restored time
    EXPECT_EQ(t.index(), 8);
    ASSERT_TRUE(t.advance());
    EXPECT_DOUBLE_EQ(t.delta_t0(), 0.25);
    EXPECT_TRUE(t.is_write_time());       // index 9: every third step, as if never stopped
}

TEST(Time, RestoredClockFollowsTheUninterruptedOneWithChangingSteps) {
    RunControl rc;
    rc.delta_t = 0.01;
    rc.end_time = 1;
    rc.write_control = WriteControl::adjustableRunTime;
    rc.write_interval = 0.1;
    Time a(rc, 0.0);
    auto propose = [](long i) { return 0.01 * (1.0 + 0.15 * static_cast<double>(i % 4)); };
    for (int i = 0; i < 5; ++i) {
        a.set_delta_t(propose(a.index()));
        ASSERT_TRUE(a.advance());
    }
    Time b(rc, 0.0);
    ASSERT_TRUE(b.restore(a.state()));
    for (int i = 0; i < 12; ++i) {
        a.set_delta_t(propose(a.index()));
        b.set_delta_t(propose(b.index()));
        ASSERT_EQ(a.advance(), b.advance());
        EXPECT_EQ(a.value(), b.value());
        EXPECT_EQ(a.delta_t(), b.delta_t());
        EXPECT_EQ(a.delta_t0(), b.delta_t0()) << "step " << a.index();
        EXPECT_EQ(a.is_write_time(), b.is_write_time());
    }
}

TEST(Time, SubCycleSplitsTheStepAndRestoresIt) {
    RunControl rc;
    rc.delta_t = 0.3;
    rc.end_time = 10;
    Time t(rc, 0.0);
    ASSERT_TRUE(t.advance());
    ASSERT_TRUE(t.advance());
    const std::vector<double> before = t.state();
    t.begin_sub_cycle(3);
    std::vector<double> values;
    while (t.next_sub_step()) {
        EXPECT_DOUBLE_EQ(t.delta_t(), 0.1);
        values.push_back(t.value());
    }
    ASSERT_EQ(values.size(), 3U);
    EXPECT_DOUBLE_EQ(values[0], 0.4);
    EXPECT_DOUBLE_EQ(values[1], 0.5);
    EXPECT_EQ(values[2], before[3]);  // exactly the whole step's time value
    EXPECT_EQ(t.sub_step(), 3);
    t.end_sub_cycle();
    EXPECT_FALSE(t.sub_cycling());
    EXPECT_EQ(t.state(), before);
}

TEST(Time, EndTimeIsJudgedByTheStepThatReachedTheTime) {
    // OpenFOAM's run(): at 0.945 the proposed step 0.12 would put endTime 1 within half a step,
    // but the step that reached 0.945 was 0.1 (1 - 0.05 > 0.945), so one more step is taken.
    RunControl rc;
    rc.delta_t = 0.1;
    rc.max_delta_t = 1;
    rc.end_time = 1.0;
    Time t(rc, 0.845);
    ASSERT_TRUE(t.advance());
    EXPECT_FALSE(t.finished());
    t.set_delta_t(0.12);
    EXPECT_TRUE(t.advance());
    EXPECT_TRUE(t.finished());
}

TEST(FunctionObjects, FindCellOnDistortedCellsAndOutside) {
    const PolyMesh m = distorted_square(6);
    for (label c = 0; c < m.n_cells(); ++c) EXPECT_EQ(find_cell(m, m.cell_centres()[static_cast<std::size_t>(c)]), c);
    EXPECT_EQ(find_cell(m, Vec3{1.5, 0.5, 0.05}), -1);
}
