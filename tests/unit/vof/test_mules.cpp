// libvof: MULES keeps a phase fraction bounded and conserved where an unlimited high-order flux
// does not; the two-phase mixture reads its properties with errors naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/zero_gradient.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/vof/mules.hpp"
#include "froude/vof/two_phase_mixture.hpp"

using namespace froude;

namespace {

/// n x n x 1 cells on the unit square; inflow sides `in` (left, bottom), outflow sides `out`.
PolyMesh square(int n) {
    const std::string N = std::to_string(n);
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + N + " " + N + R"( 1) simpleGrading (1 1 1) );
boundary (
    in { type patch; faces ((0 4 7 3) (0 1 5 4)); }
    out { type patch; faces ((1 2 6 5) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
)", "blockMeshDict"));
}

const Dict& dict_of(const std::string& text) {
    static std::map<std::string, Dict> dicts;
    auto it = dicts.find(text);
    if (it == dicts.end()) it = dicts.emplace(text, parse_dictionary(text, "bc")).first;
    return it->second;
}

/// alpha = 1 in the square [0.2, 0.4]^2, else 0; 0 on the inflow sides, zeroGradient on the outflow.
VolField<scalar> blob(const PolyMesh& m) {
    std::vector<scalar> cells(static_cast<std::size_t>(m.n_cells()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const Vec3& x = m.cell_centres()[c];
        cells[c] = (x[0] > 0.2 && x[0] < 0.4 && x[1] > 0.2 && x[1] < 0.4) ? 1.0 : 0.0;
    }
    VolField<scalar>::Boundary bcs;
    bcs.push_back(std::make_unique<FixedValue<scalar>>(m, 0, dict_of("type fixedValue; value uniform 0;"), cells));
    bcs.push_back(std::make_unique<ZeroGradient<scalar>>(m, 1, dict_of("type zeroGradient;"), cells));
    bcs.push_back(std::make_unique<Empty<scalar>>(m, 2, dict_of("type empty;"), cells));
    return VolField<scalar>("alpha", m, {}, std::move(cells), std::move(bcs));
}

struct Case {
    Case() : mesh(square(20)), schemes(parse_dictionary(R"(
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,alpha) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
)", "fvSchemes")),
             time(control(), 0), fv(mesh, schemes, time), alpha(blob(mesh)) {
        // Uniform flow (1, 0.5): Courant number 0.3 on 0.05 m cells with dt = 0.01 s.
        phi.resize(static_cast<std::size_t>(mesh.n_faces()));
        for (std::size_t f = 0; f < phi.size(); ++f) phi[f] = dot(mesh.face_areas()[f], Vec3{1.0, 0.5, 0.0});
        for (const Patch& p : mesh.patches()) {
            if (p.type == "empty") std::fill(phi.begin() + p.start, phi.begin() + p.start + p.size, 0.0);
        }
    }
    static RunControl control() {
        RunControl rc;
        rc.delta_t = 0.01;
        rc.end_time = 1;
        return rc;
    }
    scalar volume() const {
        scalar v = 0;
        for (std::size_t i = 0; i < alpha.cells().size(); ++i) v += alpha.cells()[i] * mesh.cell_volumes()[i];
        return v;
    }
    /// dt times the flux F out through the boundary faces.
    scalar outflow(std::span<const scalar> F) const {
        scalar out = 0;
        for (std::size_t f = static_cast<std::size_t>(mesh.n_internal_faces()); f < F.size(); ++f) out += F[f];
        return out * time.delta_t();
    }
    std::pair<scalar, scalar> range() const {
        const auto [lo, hi] = std::minmax_element(alpha.cells().begin(), alpha.cells().end());
        return {*lo, *hi};
    }
    BcContext ctx() const { return {time.value(), time.delta_t(), phi, nullptr}; }
    PolyMesh mesh;
    Dict schemes;
    Time time;
    FvContext fv;
    VolField<scalar> alpha;
    std::vector<scalar> phi;
};

constexpr int kSteps = 30;  // the blob moves 0.3 m by 0.15 m and stays inside the square

}  // namespace

TEST(Mules, UnlimitedCentralFluxOvershoots) {
    // The control experiment: the same explicit update without the limiter leaves [0, 1].
    Case c;
    for (int s = 0; s < kSteps; ++s) {
        c.time.advance();
        c.alpha.store_old_time(1);
        const auto F = fvc::flux(c.fv, c.phi, c.alpha, "div(phi,alpha)");
        const auto d = fvc::div(c.fv, F);
        for (std::size_t i = 0; i < d.size(); ++i) c.alpha.cells()[i] -= c.time.delta_t() * d[i];
        c.alpha.correct_boundary(c.ctx());
    }
    const auto [lo, hi] = c.range();
    EXPECT_LT(lo, -0.05);
    EXPECT_GT(hi, 1.05);
}

TEST(Mules, ExplicitSolveStaysBoundedAndConservesVolume) {
    Case c;
    const scalar v0 = c.volume();
    scalar out = 0;
    mules::Controls controls;
    controls.n_limiter_iter = 3;
    for (int s = 0; s < kSteps; ++s) {
        c.time.advance();
        c.alpha.store_old_time(1);
        std::vector<scalar> F = fvc::flux(c.fv, c.phi, c.alpha, "div(phi,alpha)");
        const std::vector<scalar> alpha0(c.alpha.cells().begin(), c.alpha.cells().end());
        mules::explicit_solve(c.fv, c.alpha, alpha0, c.phi, F, {}, {0, 1}, controls, c.ctx());
        out += c.outflow(F);
        const auto [lo, hi] = c.range();
        // The limiter guarantees the bounds to 1e-10 of their range (mules.cpp's final pass).
        ASSERT_GE(lo, -1e-10) << "step " << s;
        ASSERT_LE(hi, 1 + 1e-10) << "step " << s;
    }
    // What left through the outflow sides (the diffused tail) and what stayed add up.
    EXPECT_NEAR(c.volume() + out, v0, 1e-15);
    // The limited scheme is less diffusive than upwind: the blob keeps a cell at (nearly) one.
    EXPECT_GT(c.range().second, 0.9);
}

TEST(Mules, SemiImplicitCorrectionOfAnUpwindPredictorStaysBoundedAndConservesVolume) {
    auto run = [](bool corrected, int n_limiter_iter) {
        Case c;
        const scalar v0 = c.volume();
        scalar out = 0;
        mules::Controls controls;
        controls.n_limiter_iter = n_limiter_iter;
        SolverControls sc;
        sc.solver = "smoothSolver";
        sc.smoother = "symGaussSeidel";
        sc.tolerance = 1e-15;
        sc.max_iter = 1000;
        for (int s = 0; s < kSteps; ++s) {
            c.time.advance();
            c.alpha.store_old_time(1);
            const auto upwind = make_upwind<scalar>(c.phi);
            auto eqn = fvm::ddt(c.fv, c.alpha, "ddt(alpha)") + fvm::div(c.fv, c.phi, c.alpha, *upwind);
            eqn.solve(sc, c.ctx());
            std::vector<scalar> F = eqn.flux();
            if (corrected) {
                const std::vector<scalar> high = fvc::flux(c.fv, c.phi, c.alpha, "div(phi,alpha)");
                std::vector<scalar> corr(high.size());
                for (std::size_t f = 0; f < corr.size(); ++f) corr[f] = high[f] - F[f];
                mules::correct(c.fv, c.alpha, high, corr, {}, {0, 1}, controls, c.ctx());
                for (std::size_t f = 0; f < corr.size(); ++f) F[f] += corr[f];
            }
            out += c.outflow(F);
            const auto [lo, hi] = c.range();
            EXPECT_GE(lo, -1e-10) << "step " << s;
            EXPECT_LE(hi, 1 + 1e-10) << "step " << s;
        }
        EXPECT_NEAR(c.volume() + out, v0, 1e-15);
        return c.range().second;
    };
    const scalar upwind_peak = run(false, 3);
    // The limited correction sharpens the blob: its peak stays well above the upwind solution's.
    // One limiter pass leaves cells outside [0, 1] before the final guarantee pass; bounded either way.
    EXPECT_GT(run(true, 3), upwind_peak + 0.1);
    EXPECT_GT(run(true, 1), upwind_peak + 0.05);
}

TEST(Mules, ControlsReadOpenFoamKeysAndRejectBadValues) {
    const Dict d = parse_dictionary("nLimiterIter 5; smoothLimiter 0.1; extremaCoeff 0.2;", "fvSolution");
    const auto c = mules::Controls::from_dict(d);
    EXPECT_EQ(c.n_limiter_iter, 5);
    EXPECT_DOUBLE_EQ(c.smooth_limiter, 0.1);
    EXPECT_DOUBLE_EQ(c.extrema_coeff, 0.2);
    EXPECT_THROW(mules::Controls::from_dict(parse_dictionary("nLimiterIter 0;", "fvSolution")), InputError);
}

TEST(TwoPhaseMixture, ReadsPhasesAndRejectsNonPositiveProperties) {
    const char* good = "phases (water air); water { transportModel Newtonian; nu 1e-06; rho 1000; } air { nu [0 2 -1 0 0 0 0] 1.48e-05; rho 1; } sigma 0.07;";
    const TwoPhaseMixture m(parse_dictionary(good, "constant/transportProperties"));
    EXPECT_EQ(m.alpha1_name(), "alpha.water");
    EXPECT_DOUBLE_EQ(m.rho(0.5), 500.5);
    EXPECT_DOUBLE_EQ(m.nu(1.5), 1e-6);  // alpha clipped for the viscosity
    EXPECT_DOUBLE_EQ(m.rho_nu(0), 1.48e-5);
    auto error = [](const std::string& text) {
        try {
            TwoPhaseMixture(parse_dictionary(text, "constant/transportProperties"));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("<no error>");
    };
    EXPECT_NE(error("phases (water air); water { nu 1e-6; rho 0; } air { nu 1e-5; rho 1; } sigma 0;").find("density of phase 'water' must be positive"),
              std::string::npos);
    EXPECT_NE(error("phases (water air); water { nu -1; rho 1000; } air { nu 1e-5; rho 1; } sigma 0;").find("viscosity"), std::string::npos);
    EXPECT_NE(error("phases (water air); water { nu 1e-6; rho 1000; } sigma 0;").find("air"), std::string::npos);
}
