// GAMG (hypre BoomerAMG). A test binary of its own: hypre initialises OpenMPI, whose
// MPI_Finalize leaves blocks LeakSanitizer cannot attribute (its plugins are unloaded), so the
// asan run checks these tests with leak detection off (tests/unit/CMakeLists.txt).
#include <gtest/gtest.h>



#include "linear_problem.hpp"

using namespace froude;
using namespace froude::test;

TEST(Gamg, ReachesTheExactLinearProfile) {
    const PolyMesh m = box(40, 6);
    const Problem p = assemble(m, 0.0);
    for (const std::string entry : {"T { solver GAMG; smoother GaussSeidel; agglomerator faceAreaPair; tolerance 1e-12; }",
                                    "T { solver PCG; preconditioner { preconditioner GAMG; smoother DICGaussSeidel; } tolerance 1e-12; }"}) {
        std::vector<scalar> x(static_cast<std::size_t>(m.n_cells()), 0.0);
        const auto rep = run(entry, p, x);
        EXPECT_TRUE(rep.converged) << entry << ": " << format_solve_line(rep);
        for (label c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(x[static_cast<std::size_t>(c)], 1 - m.cell_centres()[c].x(), 1e-6) << entry;
    }
}

TEST(Gamg, AsymmetricSystemMatchesADirectSolve) {
    const PolyMesh m = box(30, 5);
    const Problem p = assemble(m, 20.0);  // convection-dominated: asymmetric, BiCGStab
    std::vector<scalar> ref(static_cast<std::size_t>(m.n_cells()), 0.0);
    ASSERT_TRUE(run("T { solver direct; }", p, ref).converged);
    for (const std::string entry : {"T { solver GAMG; tolerance 1e-13; }", "T { solver PBiCGStab; preconditioner GAMG; tolerance 1e-13; }"}) {
        std::vector<scalar> x(static_cast<std::size_t>(m.n_cells()), 0.0);
        const auto r = run(entry, p, x);
        EXPECT_TRUE(r.converged) << entry << ": " << format_solve_line(r);
        EXPECT_NE(r.note.find("BiCGStab"), std::string::npos) << r.note;
        for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], ref[i], 1e-9) << entry;
    }
}

TEST(Gamg, IterationsDoNotGrowWithTheMesh) {
    // Multigrid's point: the iterations to a fixed tolerance stay (nearly) constant as the mesh
    // is refined, where DIC-PCG's double with each halving of the spacing.
    label iterations[2] = {0, 0};
    for (int level = 0; level < 2; ++level) {
        const PolyMesh m = box(level == 0 ? 64 : 256, level == 0 ? 32 : 128);
        const Problem p = assemble(m, 0.0);
        std::vector<scalar> x(static_cast<std::size_t>(m.n_cells()), 0.0);
        const auto rep = run("T { solver GAMG; tolerance 1e-10; }", p, x);
        EXPECT_TRUE(rep.converged) << format_solve_line(rep);
        EXPECT_EQ(rep.solver, "GAMG");
        iterations[level] = rep.iterations;
    }
    EXPECT_LE(iterations[1], (iterations[0] * 13 + 9) / 10) << iterations[0] << " -> " << iterations[1];
}

TEST(Gamg, KeepsItsHierarchyWhileTheMatrixChangesLittle) {
    const PolyMesh m = box(32, 16);
    Problem p = assemble(m, 0.0);
    LinearSolverRegistry reg("linear solver");
    register_linear_solvers(reg);
    const auto solver = make_linear_solver(reg, controls("T { solver GAMG; tolerance 1e-10; amgRebuildTolerance 0.05; }"));
    std::vector<scalar> x(static_cast<std::size_t>(m.n_cells()), 0.0);
    auto rep = solver->solve(p.A, x, p.b);
    EXPECT_NE(rep.note.find("BoomerAMG"), std::string::npos) << rep.note;
    EXPECT_NE(rep.note.find("preconditioning CG"), std::string::npos) << rep.note;
    for (auto& v : p.A.values()) v *= 1.01;  // 1 % change: the hierarchy is kept
    std::fill(x.begin(), x.end(), 0.0);
    rep = solver->solve(p.A, x, p.b);
    EXPECT_TRUE(rep.converged);
    EXPECT_TRUE(rep.note.empty());  // said once
    EXPECT_EQ(solver->setup_stats().setups, 1);
    EXPECT_EQ(solver->setup_stats().updates, 2);
    for (label c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(x[static_cast<std::size_t>(c)], (1 - m.cell_centres()[c].x()) / 1.01, 1e-7);
    for (auto& v : p.A.values()) v *= 1.5;  // 50 %: rebuilt
    rep = solver->solve(p.A, x, p.b);
    EXPECT_EQ(solver->setup_stats().setups, 2);
}


TEST(Gamg, ARestoredHierarchySolvesAsTheKeptOne) {
    // A continued run hands a new solver the coefficients the old one's hierarchy came from: its
    // solves then equal the uninterrupted solver's to the last bit (the restart of a GAMG run).
    const PolyMesh m = box(32, 16);
    Problem p = assemble(m, 0.0);
    LinearSolverRegistry reg("linear solver");
    register_linear_solvers(reg);
    for (const std::string entry : {"T { solver GAMG; tolerance 1e-10; }", "T { solver PCG; preconditioner GAMG; tolerance 1e-10; }"}) {
        Problem q = p;
        const auto kept = make_linear_solver(reg, controls(entry));
        std::vector<scalar> x(static_cast<std::size_t>(m.n_cells()), 0.0);
        kept->solve(q.A, x, q.b);
        for (auto& v : q.A.values()) v *= 1.2;  // kept under the default rule (a coefficient doubled or halved)
        const std::vector<scalar> state = kept->kept_state();
        ASSERT_EQ(state.size(), q.A.values().size()) << entry;
        std::vector<scalar> x_kept(x.size(), 0.0), x_restored(x.size(), 0.0), x_fresh(x.size(), 0.0);
        const auto r_kept = kept->solve(q.A, x_kept, q.b);
        EXPECT_EQ(kept->setup_stats().setups, 1) << entry;
        const auto restored = make_linear_solver(reg, controls(entry));
        restored->restore_kept_state(state);
        const auto r_restored = restored->solve(q.A, x_restored, q.b);
        EXPECT_EQ(r_restored.iterations, r_kept.iterations) << entry;
        EXPECT_EQ(x_restored, x_kept) << entry;
        // Without the state, a new solver builds from the new matrix: another (here different) answer.
        const auto fresh = make_linear_solver(reg, controls(entry));
        fresh->solve(q.A, x_fresh, q.b);
        EXPECT_NE(x_fresh, x_kept) << entry;
    }
}
