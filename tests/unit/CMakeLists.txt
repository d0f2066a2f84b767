# Unit tests mirror the source tree: tests/unit/<lib>/test_<file>.cpp, one executable per library.
file(GLOB FROUDE_CORE_TESTS CONFIGURE_DEPENDS core/test_*.cpp)
add_executable(test_core ${FROUDE_CORE_TESTS})
target_link_libraries(test_core PRIVATE froude::core GTest::gtest_main Eigen3::Eigen froude_warnings)
target_compile_definitions(test_core PRIVATE
    FROUDE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    FROUDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_core PROPERTIES LABELS "fast" DISCOVERY_TIMEOUT 60)
