// The finite-volume operators and linear solvers across processor patches (run under mpirun -np 2
// and -np 3). Every rank builds the same whole non-orthogonal mesh, solves on it serially, splits it
// as decomposePar would, solves the same problem on its own part with processor boundary conditions,
// and compares its cells with the whole mesh's: the discretisation must be the same (processor faces
// are internal faces), so the answers agree to the solvers' tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/processor.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/parallel/decomposition.hpp"
#include "meshes.hpp"

using namespace froude;

namespace {

/// A 2-D box with its interior points moved at random (same seed on every rank): non-orthogonal,
/// skewed cells everywhere inside.
PolyMesh distorted_box(int nx, int ny) {
    const PolyMesh m = test::mpi_box(nx, ny);
    std::vector<Vec3> pts(m.points().begin(), m.points().end());
    std::mt19937 rng(11);
    const scalar h = 2.0 / ny;
    std::uniform_real_distribution<double> u(-0.25 * h, 0.25 * h);
    std::map<std::pair<long, long>, Vec3> moved;  // one move per (x, y) column, front and back alike
    for (auto& p : pts) {
        if (p[0] < 0.5 * h || p[0] > 3 - 0.5 * h || p[1] < 0.5 * h || p[1] > 2 - 0.5 * h) continue;
        const auto key = std::make_pair(std::lround(p[0] * 1e6), std::lround(p[1] * 1e6));
        auto it = moved.find(key);
        if (it == moved.end()) it = moved.emplace(key, Vec3{u(rng), u(rng), 0}).first;
        p += it->second;
    }
    std::vector<label> off(m.face_offsets().begin(), m.face_offsets().end());
    std::vector<label> fp(m.face_point_labels().begin(), m.face_point_labels().end());
    std::vector<label> own(m.owner().begin(), m.owner().end()), nei(m.neighbour().begin(), m.neighbour().end());
    return PolyMesh(std::move(pts), std::move(off), std::move(fp), std::move(own), std::move(nei), m.patches());
}

const Dict& bc_dict(const std::string& type) {
    static std::map<std::string, Dict> dicts;
    auto it = dicts.find(type);
    if (it == dicts.end()) it = dicts.emplace(type, parse_dictionary("type " + type + "; value uniform 0;", "bc")).first;
    return it->second;
}

scalar wall_value(const Vec3& x) { return 1 + x[0] * x[0] - 2 * x[1] + x[0] * x[1]; }
scalar source(const Vec3& x) { return std::sin(2 * x[0]) * std::cos(3 * x[1]); }

/// T = 0 in the cells; fixedValue wall_value() on walls, empty, processor on processor patches.
VolField<scalar> make_field(const PolyMesh& m) {
    std::vector<scalar> cells(static_cast<std::size_t>(m.n_cells()), 0.0);
    VolField<scalar>::Boundary bcs;
    for (std::size_t p = 0; p < m.patches().size(); ++p) {
        const Patch& patch = m.patches()[p];
        const auto pl = static_cast<label>(p);
        if (patch.type == "empty") {
            bcs.push_back(std::make_unique<Empty<scalar>>(m, pl, bc_dict("empty"), cells));
        } else if (patch.type == "processor") {
            bcs.push_back(std::make_unique<Processor<scalar>>(m, pl, bc_dict("processor"), cells));
        } else {
            auto bc = std::make_unique<FixedValue<scalar>>(m, pl, bc_dict("fixedValue"), cells);
            std::vector<scalar> v(static_cast<std::size_t>(patch.size));
            for (std::size_t i = 0; i < v.size(); ++i) v[i] = wall_value(m.face_centres()[static_cast<std::size_t>(patch.start) + i]);
            bc->restore_values(v);
            bcs.push_back(std::move(bc));
        }
    }
    return VolField<scalar>("T", m, {}, std::move(cells), std::move(bcs));
}

RunControl control() {
    RunControl rc;
    rc.delta_t = 0.1;
    rc.end_time = 1;
    return rc;
}

const char* kSchemes = R"(
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; ls leastSquares; }
divSchemes { default none; div(phi,T) Gauss upwind; lu Gauss linearUpwind ls; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
)";

const char* kSolvers = R"(
pcg { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; maxIter 5000; }
bicg { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; maxIter 5000; }
gs { solver smoothSolver; smoother GaussSeidel; tolerance 1e-13; relTol 0; maxIter 20000; }
amg { solver PCG; preconditioner GAMG; tolerance 1e-14; relTol 0; maxIter 5000; }
)";

/// One problem on a mesh: the diffusion (and, with `convect`, upwind convection by a uniform
/// velocity) of T with a source, solved by the solver entry `solver`.
std::vector<scalar> solve(const PolyMesh& m, const Communicator& comm, const std::string& solver, bool convect, const std::string& div_key) {
    const Dict sch = parse_dictionary(kSchemes, "fvSchemes");
    const Dict sol = parse_dictionary(kSolvers, "fvSolution");
    Time time(control(), 0);
    FvContext fv(m, sch, time, comm);
    VolField<scalar> T = make_field(m);
    std::vector<scalar> s(static_cast<std::size_t>(m.n_cells()));
    for (std::size_t c = 0; c < s.size(); ++c) s[c] = source(m.cell_centres()[c]);
    auto eqn = fvm::laplacian(fv, 0.5, T, "laplacian(T)") == s;
    if (convect) {
        std::vector<scalar> flux(static_cast<std::size_t>(m.n_faces()));
        for (std::size_t f = 0; f < flux.size(); ++f) flux[f] = dot(m.face_areas()[f], Vec3{1.0, 0.4, 0});
        const SurfaceField<scalar> phi("phi", m, {}, flux);
        eqn = fvm::div(fv, phi, T, div_key) - std::move(eqn);
    }
    eqn.solve(SolverControls::from_dict(sol, solver));
    return {T.cells().begin(), T.cells().end()};
}

/// Solves on the whole mesh and on this rank's part of it; the part's cells equal the whole's.
void check(const PolyMesh& whole, const std::vector<label>& proc, const std::string& solver, bool convect, scalar tolerance,
           const std::string& div_key = "div(phi,T)") {
    const Communicator& comm = Communicator::world();
    const auto serial = solve(whole, Communicator::self(), solver, convect, div_key);
    auto subs = split_mesh(whole, proc, comm.size());
    const SubMesh& mine = subs[static_cast<std::size_t>(comm.rank())];
    const auto part = solve(mine.mesh, comm, solver, convect, div_key);
    scalar scale = 0, worst = 0;
    for (scalar v : serial) scale = std::max(scale, std::abs(v));
    for (std::size_t c = 0; c < part.size(); ++c) worst = std::max(worst, std::abs(part[c] - serial[static_cast<std::size_t>(mine.cell_addressing[c])]));
    worst = comm.max(worst);
    EXPECT_LT(worst, tolerance * scale) << solver << ": largest difference " << worst << " of max |T| " << scale;
}

/// Strips in x, one per rank.
std::vector<label> strips(const PolyMesh& m, int n) {
    std::vector<label> proc;
    for (const Vec3& c : m.cell_centres()) proc.push_back(std::min<label>(n - 1, static_cast<label>(c[0] / 3.0 * n)));
    return proc;
}

/// Patches of 2 x 2 cells dealt round the ranks: cells touching two or three other processors.
std::vector<label> patchwork(const PolyMesh& m, int n) {
    std::vector<label> proc;
    for (const Vec3& c : m.cell_centres()) {
        const auto i = static_cast<long>(c[0] / 0.25), j = static_cast<long>(c[1] / (2.0 / 6));
        proc.push_back(static_cast<label>((i / 2 + j / 2 + (i / 2) * (j / 2)) % n));
    }
    return proc;
}

}  // namespace

TEST(ParallelFv, DiffusionOnANonOrthogonalMeshMatchesTheSerialSolvePcg) {
    const PolyMesh whole = distorted_box(12, 6);
    check(whole, strips(whole, Communicator::world().size()), "pcg", false, 1e-10);
    check(whole, patchwork(whole, Communicator::world().size()), "pcg", false, 1e-10);
}

TEST(ParallelFv, UpwindConvectionDiffusionMatchesTheSerialSolveBiCGStab) {
    const PolyMesh whole = distorted_box(12, 6);
    check(whole, patchwork(whole, Communicator::world().size()), "bicg", true, 1e-10);
}

TEST(ParallelFv, LinearUpwindTakesTheUpwindCellAndGradientAcrossProcessors) {
    // The deferred correction (C_f - C_U) . grad_U with U on the other side of processor faces.
    const PolyMesh whole = distorted_box(12, 6);
    check(whole, patchwork(whole, Communicator::world().size()), "bicg", true, 1e-10, "lu");
}

TEST(ParallelFv, GaussSeidelSeesTheCellsAcrossProcessors) {
    const PolyMesh whole = distorted_box(12, 6);
    check(whole, strips(whole, Communicator::world().size()), "gs", false, 1e-9);
}

TEST(ParallelFv, AmgPreconditionedCgMatchesTheSerialSolve) {
    const PolyMesh whole = distorted_box(12, 6);
    check(whole, patchwork(whole, Communicator::world().size()), "amg", false, 1e-10);
}

TEST(ParallelFv, LeastSquaresAndGaussGradientsAreTheSerialOnes) {
    const PolyMesh whole = distorted_box(12, 6);
    const Communicator& comm = Communicator::world();
    const auto proc = patchwork(whole, comm.size());
    auto subs = split_mesh(whole, proc, comm.size());
    const SubMesh& mine = subs[static_cast<std::size_t>(comm.rank())];
    const Dict sch = parse_dictionary(kSchemes, "fvSchemes");
    Time time(control(), 0);
    auto grads = [&](const PolyMesh& m, const Communicator& c, const std::string& key) {
        FvContext fv(m, sch, time, c);
        VolField<scalar> T = make_field(m);
        for (std::size_t i = 0; i < T.cells().size(); ++i) T.cells()[i] = source(m.cell_centres()[i]);
        T.correct_boundary();
        return fvc::grad(fv, T, key);
    };
    for (const std::string key : {"ls", "grad(T)"}) {
        const auto serial = grads(whole, Communicator::self(), key);
        const auto part = grads(mine.mesh, comm, key);
        scalar worst = 0;
        for (std::size_t c = 0; c < part.size(); ++c) worst = std::max(worst, mag(part[c] - serial[static_cast<std::size_t>(mine.cell_addressing[c])]));
        EXPECT_LT(comm.max(worst), 1e-12) << key;
    }
}

TEST(ParallelFv, AReferenceLevelIsNeededOnlyWhenNoRankFixesIt) {
    // Only the ranks holding wall faces have a fixed value; the others must not think p is free.
    const PolyMesh whole = distorted_box(12, 6);
    const Communicator& comm = Communicator::world();
    auto subs = split_mesh(whole, strips(whole, comm.size()), comm.size());
    const SubMesh& mine = subs[static_cast<std::size_t>(comm.rank())];
    const Dict sch = parse_dictionary(kSchemes, "fvSchemes");
    Time time(control(), 0);
    FvContext fv(mine.mesh, sch, time, comm);
    VolField<scalar> T = make_field(mine.mesh);
    const auto eqn = fvm::laplacian(fv, 1.0, T, "laplacian(T)");
    EXPECT_FALSE(eqn.needs_reference());
}
