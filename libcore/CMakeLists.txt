# froude::core — mesh, case I/O, fields, BCs and (later) the finite-volume machinery.
file(GLOB_RECURSE FROUDE_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
# The sources that use CGAL are compiled on their own: CGAL's target brings -frounding-math,
# which the numerics must not get.
set(FROUDE_CORE_CGAL_SOURCES src/mesh/surface_side.cpp src/mesh/triangle_distance.cpp src/mesh/triangle_search.cpp)
foreach(f ${FROUDE_CORE_CGAL_SOURCES})
    list(REMOVE_ITEM FROUDE_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
add_library(froude_core_cgal OBJECT ${FROUDE_CORE_CGAL_SOURCES})
set_target_properties(froude_core_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(froude_core_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(froude_core_cgal PRIVATE cxx_std_20)
if(FROUDE_LABEL64)
    target_compile_definitions(froude_core_cgal PRIVATE FROUDE_LABEL64)
endif()
target_link_libraries(froude_core_cgal PRIVATE CGAL::CGAL froude_warnings)
add_library(froude_core SHARED ${FROUDE_CORE_SOURCES} $<TARGET_OBJECTS:froude_core_cgal>)
add_library(froude::core ALIAS froude_core)
set_target_properties(froude_core PROPERTIES OUTPUT_NAME froude_core VERSION ${PROJECT_VERSION})
target_include_directories(froude_core PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(froude_core PUBLIC cxx_std_20)
if(FROUDE_LABEL64)
    target_compile_definitions(froude_core PUBLIC FROUDE_LABEL64)
endif()
target_compile_definitions(froude_core PRIVATE FROUDE_SOURCE_ETC="${PROJECT_SOURCE_DIR}/etc")
# HDF5, zlib, hypre, MPI, SuiteSparse, scotch, METIS and CGAL stay private: they never appear in public headers.
target_include_directories(froude_core SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS} ${HYPRE_INCLUDE_DIR} ${SUITESPARSE_INCLUDE_DIR}
    ${SCOTCH_INCLUDE_DIR} ${METIS_INCLUDE_DIR})
target_link_libraries(froude_core PRIVATE ${HDF5_C_LIBRARIES} ZLIB::ZLIB MPI::MPI_C ${HYPRE_LIBRARY} ${CHOLMOD_LIBRARY}
    ${UMFPACK_LIBRARY} ${SCOTCH_LIBRARY} ${SCOTCHERR_LIBRARY} ${METIS_LIBRARY} froude_warnings)
install(TARGETS froude_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
