// Overset connectivity update on about 1M cells in three component grids (issue 8's benchmark):
// a background box [-2, 2]^3 of n^3 cells and two hollow-cube component grids (a shell of six
// blocks round a cube body whose faces are walls, its outside an overset patch), one of them turned
// 30 degrees. Times Connectivity::update (hole cut, donor search, weights) at rest and after
// a small rotation of the turned grid (a moving step: points moved, geometry recomputed first).
//   bench_overset [cells per direction of the background, default 80] [Google Benchmark options]
#include <benchmark/benchmark.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/motion/solid_body_motion.hpp"
#include "froude/overset/connectivity.hpp"

namespace {

int g_n = 80;

/// The six blocks of a hollow cube centred at (cx, 0, 0), outer half-width a, body half-width b,
/// turned by `angle` about z; n x n cells on each face, m through the shell. Vertex labels from `v0`.
std::string hollow_cube(double cx, double a, double b, double angle, int n, int m, int v0, std::string& vertices, std::string& walls,
                        std::string& overset) {
    auto point = [&](double x, double y, double z) {
        const double c = std::cos(angle), s = std::sin(angle);
        return "(" + std::to_string(cx + c * x - s * y) + " " + std::to_string(s * x + c * y) + " " + std::to_string(z) + ") ";
    };
    for (const double h : {a, b}) {
        vertices += point(-h, -h, -h) + point(h, -h, -h) + point(h, h, -h) + point(-h, h, -h) + point(-h, -h, h) + point(h, -h, h) +
                    point(h, h, h) + point(-h, h, h) + "\n";
    }
    // Each face's outer quadrilateral, ordered so that its normal points inwards (blockMesh's right-handed hex).
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
    std::string blocks;
    auto label = [&](int k, bool inner) { return std::to_string(v0 + k + (inner ? 8 : 0)); };
    for (const auto& f : faces) {
        std::string o, i;
        for (const int k : f) {
            o += label(k, false) + " ";
            i += label(k, true) + " ";
        }
        blocks += "hex (" + o + i + ") component (" + std::to_string(n) + " " + std::to_string(n) + " " + std::to_string(m) +
                  ") simpleGrading (1 1 1)\n";
        overset += "(" + o + ") ";
        walls += "(" + i + ") ";
    }
    return blocks;
}

struct Problem {
    froude::PolyMesh mesh;
    std::vector<froude::scalar> zone;
    std::unique_ptr<froude::overset::ComponentGrids> grids;
    std::unique_ptr<froude::overset::Connectivity> connectivity;
    std::vector<froude::label> turned_points;
    std::vector<froude::Vec3> points0;
};

Problem& problem() {
    static Problem p = [] {
        Problem q;
        const int n = g_n;
        const int m = std::max(4, n / 5), nc = std::max(8, (n * 5) / 8);
        std::string vertices = "(-2 -2 -2) (2 -2 -2) (2 2 -2) (-2 2 -2) (-2 -2 2) (2 -2 2) (2 2 2) (-2 2 2)\n";
        std::string walls1, walls2, over1, over2;
        std::string blocks = "hex (0 1 2 3 4 5 6 7) (" + std::to_string(n) + " " + std::to_string(n) + " " + std::to_string(n) + ") simpleGrading (1 1 1)\n";
        const std::string b1 = hollow_cube(-0.9, 0.6, 0.3, 0.0, nc, m, 8, vertices, walls1, over1);
        const std::string b2 = hollow_cube(0.9, 0.6, 0.3, 0.5236, nc, m, 24, vertices, walls2, over2);
        // The two components: separate cellZones (zoneID 1 and 2).
        std::string b2z = b2;
        for (std::size_t k = b2z.find("component"); k != std::string::npos; k = b2z.find("component", k + 1)) b2z.replace(k, 9, "componentB");
        const std::string text = "vertices (" + vertices + ");\nblocks (" + blocks + b1 + b2z + ");\nboundary (\n"
                                 " outside { type patch; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }\n"
                                 " body { type wall; faces (" + walls1 + walls2 + "); }\n"
                                 " overset { type overset; faces (" + over1 + over2 + "); }\n);\n";
        q.mesh = froude::block_mesh(froude::parse_dictionary(text, "blockMeshDict"));
        q.zone.assign(static_cast<std::size_t>(q.mesh.n_cells()), 0.0);
        for (const froude::Zone& z : q.mesh.cell_zones()) {
            for (const froude::label c : z.items) q.zone[static_cast<std::size_t>(c)] = z.name == "component" ? 1.0 : 2.0;
            if (z.name != "componentB") continue;
            std::vector<char> seen(static_cast<std::size_t>(q.mesh.n_points()), 0);
            const auto off = q.mesh.cell_face_offsets();
            const auto cf = q.mesh.cell_face_labels();
            for (const froude::label c : z.items)
                for (froude::label i = off[static_cast<std::size_t>(c)]; i < off[static_cast<std::size_t>(c) + 1]; ++i)
                    for (const froude::label pt : q.mesh.face(cf[static_cast<std::size_t>(i)]))
                        if (!seen[static_cast<std::size_t>(pt)]++) q.turned_points.push_back(pt);
        }
        q.points0.assign(q.mesh.points().begin(), q.mesh.points().end());
        q.grids = std::make_unique<froude::overset::ComponentGrids>(q.mesh, q.zone, "zoneID");
        froude::overset::ConnectivitySettings s;
        s.method = froude::overset::WeightMethod::least_squares;
        s.max_orphans = 1 << 30;
        q.connectivity = std::make_unique<froude::overset::Connectivity>(*q.grids, s);
        return q;
    }();
    return p;
}

void report(benchmark::State& state, const froude::overset::ConnectivityReport& r, const Problem& p) {
    state.counters["cells"] = p.mesh.n_cells();
    state.counters["holes"] = r.holes;
    state.counters["receptors"] = r.receptors;
    state.counters["orphans"] = r.orphans;
    state.counters["s_holes"] = r.seconds_holes;
    state.counters["s_donors"] = r.seconds_donors;
    state.counters["s_weights"] = r.seconds_weights;
}

void BM_ConnectivityAtRest(benchmark::State& state) {
    Problem& p = problem();
    froude::overset::ConnectivityReport r;
    for (auto _ : state) benchmark::DoNotOptimize(p.connectivity->update(r));
    report(state, r, p);
}

void BM_ConnectivityAfterAMove(benchmark::State& state) {
    // Each iteration turns the second component 0.2 degrees further about its axis, then updates.
    Problem& p = problem();
    froude::overset::ConnectivityReport r;
    int step = 0;
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<froude::Vec3> x = p.points0;
        const froude::Tensor R = froude::axis_rotation({0, 0, 1}, 0.0035 * ++step);
        for (const froude::label pt : p.turned_points) {
            const froude::Vec3 d = p.points0[static_cast<std::size_t>(pt)] - froude::Vec3{0.9, 0, 0};
            x[static_cast<std::size_t>(pt)] = froude::Vec3{0.9, 0, 0} + froude::rotate(R, d);
        }
        p.mesh.move_points(std::move(x));
        state.ResumeTiming();
        benchmark::DoNotOptimize(p.connectivity->update(r));
    }
    report(state, r, p);
}

}  // namespace

BENCHMARK(BM_ConnectivityAtRest)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ConnectivityAfterAMove)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) {
    if (argc > 1 && argv[1][0] != '-') {
        g_n = std::stoi(argv[1]);
        --argc;
        ++argv;
    }
    benchmark::Initialize(&argc, argv);
    std::cout << "background " << g_n << "^3 cells; building the mesh...\n";
    const Problem& p = problem();
    std::cout << p.mesh.n_cells() << " cells in 3 component grids\n";
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
