cmake_minimum_required(VERSION 3.25)
project(Froude VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

option(FROUDE_LABEL64 "Use 64-bit labels (cell/face/point indices)" OFF)
option(FROUDE_WERROR "Treat warnings as errors" OFF)
option(FROUDE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FROUDE_BENCH "Build benchmarks (Google Benchmark)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(GNUInstallDirs)
# Executables find the shared libraries next to them after install.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/FroudeWarnings.cmake)
include(cmake/FroudeTargets.cmake)

find_package(ZLIB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# CTest's BUILD_TESTING option (default ON) before CGAL's config, which declares its own default OFF.
include(CTest)
find_package(CGAL REQUIRED)
# hypre (BoomerAMG, GAMG's mapping) is built with OpenMPI on Debian; SuiteSparse gives the direct solvers.
find_package(MPI REQUIRED COMPONENTS C)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
# decomposePar's graph partitioners (method scotch, metis).
find_path(SCOTCH_INCLUDE_DIR scotch.h PATH_SUFFIXES scotch REQUIRED)
find_library(SCOTCH_LIBRARY scotch REQUIRED)
find_library(SCOTCHERR_LIBRARY scotcherr REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

# Files Froude ships for #includeEtc (caseDicts/...), found at run time relative to the binary
# (installed) or the source tree (build tree).
install(DIRECTORY etc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/froude/etc)

add_subdirectory(libcore)
add_subdirectory(libvof)
add_subdirectory(liboverset)
add_subdirectory(lib6dof)
add_subdirectory(solvers)
add_subdirectory(utilities)

if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
if(FROUDE_FUZZ)
    enable_testing()
    add_subdirectory(tests/fuzz)
endif()
