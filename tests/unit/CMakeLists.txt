# Unit tests mirror the source tree: tests/unit/<lib>/test_<file>.cpp, one executable per library.
file(GLOB FROUDE_CORE_TESTS CONFIGURE_DEPENDS core/test_*.cpp)
add_executable(test_core ${FROUDE_CORE_TESTS})
target_link_libraries(test_core PRIVATE froude::core GTest::gtest_main Eigen3::Eigen froude_warnings)
target_compile_definitions(test_core PRIVATE
    FROUDE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    FROUDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_core PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)

# GAMG's tests apart: hypre initialises OpenMPI, whose MPI_Finalize leaves blocks LeakSanitizer
# cannot attribute (they belong to unloaded OpenMPI plugins), so leak detection is off for them.
add_executable(test_core_amg core_amg/test_amg.cpp)
target_include_directories(test_core_amg PRIVATE core)
target_link_libraries(test_core_amg PRIVATE froude::core GTest::gtest_main froude_warnings)
gtest_discover_tests(test_core_amg DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "fast" ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# MPI tests: one executable run by mpirun on 2 and 3 ranks (3 on a 2-core machine oversubscribes;
# as root OpenMPI needs its permission flags). Leak detection off as for the AMG tests.
find_program(FROUDE_MPIRUN NAMES mpirun)
add_executable(test_core_mpi core_mpi/test_halo.cpp core_mpi/test_parallel_fv.cpp)
target_link_libraries(test_core_mpi PRIVATE froude::core GTest::gtest_main froude_warnings)
if(FROUDE_MPIRUN)
    foreach(np 2 3)
        add_test(NAME core_mpi_np${np} COMMAND ${FROUDE_MPIRUN} --allow-run-as-root --oversubscribe -np ${np} $<TARGET_FILE:test_core_mpi>)
        set_tests_properties(core_mpi_np${np} PROPERTIES LABELS "fast" TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endforeach()
endif()

# libvof: MULES, mixture, interface.
file(GLOB FROUDE_VOF_TESTS CONFIGURE_DEPENDS vof/test_*.cpp)
add_executable(test_vof ${FROUDE_VOF_TESTS})
target_link_libraries(test_vof PRIVATE froude::vof GTest::gtest_main froude_warnings)
gtest_discover_tests(test_vof PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)

# lib6dof: links froude::sixdof alone (Eigen only), as DESIGN.md requires.
file(GLOB FROUDE_SIXDOF_TESTS CONFIGURE_DEPENDS sixdof/test_*.cpp)
add_executable(test_sixdof ${FROUDE_SIXDOF_TESTS})
target_link_libraries(test_sixdof PRIVATE froude::sixdof GTest::gtest_main froude_warnings)
target_compile_definitions(test_sixdof PRIVATE FROUDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sixdof PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)

# froude::ship: case dictionaries -> lib6dof.
file(GLOB FROUDE_SHIP_TESTS CONFIGURE_DEPENDS ship/test_*.cpp)
add_executable(test_ship ${FROUDE_SHIP_TESTS})
target_link_libraries(test_ship PRIVATE froude::ship GTest::gtest_main froude_warnings)
gtest_discover_tests(test_ship PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)

# liboverset: connectivity on small blockMesh meshes.
file(GLOB FROUDE_OVERSET_TESTS CONFIGURE_DEPENDS overset/test_*.cpp)
add_executable(test_overset ${FROUDE_OVERSET_TESTS})
target_link_libraries(test_overset PRIVATE froude::overset froude::vof GTest::gtest_main froude_warnings)
gtest_discover_tests(test_overset PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)

# snappyHexMesh's phases (compiled from the utility's sources: they live with the executable).
file(GLOB FROUDE_SNAPPY_TESTS CONFIGURE_DEPENDS snappy/test_*.cpp)
add_executable(test_snappy ${FROUDE_SNAPPY_TESTS}
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/castellation.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/snapping.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/mesh_motion.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/layers.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/layer_patch.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/layer_shrink.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/level0_edge.cpp
    ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh/snappy_settings.cpp)
target_include_directories(test_snappy PRIVATE ${PROJECT_SOURCE_DIR}/utilities/snappyHexMesh core)
target_link_libraries(test_snappy PRIVATE froude::core GTest::gtest_main froude_warnings)
target_compile_definitions(test_snappy PRIVATE FROUDE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_snappy PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)
