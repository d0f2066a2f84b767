# froude::vof — phase-fraction transport (MULES), two-phase mixture, p_rgh and the interFoam-like
# two-phase algorithm; wave theories and wave zones later (issue 6).
file(GLOB_RECURSE FROUDE_VOF_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(froude_vof SHARED ${FROUDE_VOF_SOURCES})
add_library(froude::vof ALIAS froude_vof)
set_target_properties(froude_vof PROPERTIES OUTPUT_NAME froude_vof VERSION ${PROJECT_VERSION})
target_include_directories(froude_vof PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(froude_vof PUBLIC froude::core PRIVATE Eigen3::Eigen froude_warnings)
install(TARGETS froude_vof LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
