# libFuzzer targets (clang, `cmake --preset fuzz`), each run for FROUDE_FUZZ_SECONDS through ctest
# with the committed seed corpus; any crash, hang or sanitizer report fails the test.
set(FROUDE_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz target runs under ctest")
foreach(target dictionary polymesh)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE froude::core)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${target})
    add_test(NAME fuzz_${target}
        COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                $<TARGET_FILE:fuzz_${target}> -max_total_time=${FROUDE_FUZZ_SECONDS} -timeout=10
                -rss_limit_mb=4096 -print_final_stats=1 ${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_${target} PROPERTIES LABELS "fuzz" TIMEOUT 600)
    file(MAKE_DIRECTORY ${corpus})
endforeach()
target_compile_definitions(fuzz_polymesh PRIVATE
    FROUDE_FUZZ_SEED_MESH="${PROJECT_SOURCE_DIR}/tests/data/blockMesh/twoBlocks/constant/polyMesh")
