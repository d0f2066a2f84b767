# froude::overset — component grids, hole cutting, donor search, fringes, weights, orphans, and the
# CellCoupling libcore's equations apply (DESIGN.md). The wall-side test uses CGAL and is compiled
# on its own (CGAL's -frounding-math must not reach the numerics).
file(GLOB_RECURSE FROUDE_OVERSET_SOURCES CONFIGURE_DEPENDS src/*.cpp)
set(FROUDE_OVERSET_CGAL_SOURCES src/wall_side.cpp)
foreach(f ${FROUDE_OVERSET_CGAL_SOURCES})
    list(REMOVE_ITEM FROUDE_OVERSET_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
add_library(froude_overset_cgal OBJECT ${FROUDE_OVERSET_CGAL_SOURCES})
set_target_properties(froude_overset_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(froude_overset_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(froude_overset_cgal PRIVATE froude::core CGAL::CGAL froude_warnings)
add_library(froude_overset SHARED ${FROUDE_OVERSET_SOURCES} $<TARGET_OBJECTS:froude_overset_cgal>)
add_library(froude::overset ALIAS froude_overset)
set_target_properties(froude_overset PROPERTIES OUTPUT_NAME froude_overset VERSION ${PROJECT_VERSION})
target_include_directories(froude_overset PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(froude_overset PUBLIC froude::core PRIVATE Eigen3::Eigen froude_warnings)
install(TARGETS froude_overset LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
