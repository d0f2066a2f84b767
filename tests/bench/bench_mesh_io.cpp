// Mesh and output throughput: read a binary polyMesh, compute its geometry, write one HDF5 time.
//   bench_mesh_io <case with constant/polyMesh> [Google Benchmark options]
// Reports seconds per operation and the bytes per cell that topology + geometry hold.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>

#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/xdmf_writer.hpp"

namespace {

std::filesystem::path g_case;

void BM_ReadPolyMesh(benchmark::State& state) {
    for (auto _ : state) {
        froude::PolyMesh mesh = froude::read_poly_mesh(g_case / "constant" / "polyMesh");
        benchmark::DoNotOptimize(mesh.n_cells());
        state.counters["cells"] = mesh.n_cells();
        state.counters["bytes_per_cell"] = static_cast<double>(mesh.memory_bytes()) / mesh.n_cells();
    }
}

void BM_ComputeGeometry(benchmark::State& state) {
    froude::PolyMesh mesh = froude::read_poly_mesh(g_case / "constant" / "polyMesh");
    for (auto _ : state) {
        mesh.compute_geometry();
        benchmark::DoNotOptimize(mesh.cell_volumes().data());
    }
    state.counters["cells"] = mesh.n_cells();
}

void BM_WriteHdf5Time(benchmark::State& state) {
    const froude::PolyMesh mesh = froude::read_poly_mesh(g_case / "constant" / "polyMesh");
    const auto out = std::filesystem::temp_directory_path() / "froude_bench_h5";
    std::filesystem::remove_all(out);
    std::filesystem::create_directories(out);
    froude::write_mesh_xdmf(mesh, out);
    froude::TimeData t;
    t.time = 1;
    t.time_name = "1";
    froude::FieldData p{"p", "volScalarField", 1, std::vector<double>(static_cast<std::size_t>(mesh.n_cells()), 1.5), {}, "[0 2 -2 0 0 0 0]", ""};
    froude::FieldData U{"U", "volVectorField", 3, std::vector<double>(static_cast<std::size_t>(mesh.n_cells()) * 3, 0.5), {}, "[0 1 -1 0 0 0 0]", ""};
    t.fields = {p, U};
    for (auto _ : state) froude::write_time_h5(mesh, out, t);
    state.counters["MB_written"] = static_cast<double>(std::filesystem::file_size(out / "froude" / "1.h5")) / 1e6;
}

}  // namespace

BENCHMARK(BM_ReadPolyMesh)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ComputeGeometry)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_WriteHdf5Time)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') {
        std::cerr << "usage: bench_mesh_io <case directory> [benchmark options]\n";
        return 1;
    }
    g_case = argv[1];
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
