# Benchmarks (Google Benchmark), never run as tests; see tests/bench/README.md and
# docs/PERFORMANCE.md for the commands and the figures.
find_package(benchmark REQUIRED)
add_executable(bench_mesh_io bench_mesh_io.cpp)
target_link_libraries(bench_mesh_io PRIVATE froude::core benchmark::benchmark froude_warnings)
add_executable(bench_sixdof bench_sixdof.cpp)
target_link_libraries(bench_sixdof PRIVATE froude::sixdof benchmark::benchmark froude_warnings)
add_executable(bench_overset bench_overset.cpp)
target_link_libraries(bench_overset PRIVATE froude::overset benchmark::benchmark froude_warnings)
