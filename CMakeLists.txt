cmake_minimum_required(VERSION 3.25)
project(systole VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every executable lands in build/bin, so the launcher finds its siblings.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SYSTOLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(SYSTOLE_SANITIZE)
  # UBSan without its pointer checks (alignment, null, object-size): with them, g++ 12 took 2-4x
  # longer on the Eigen-heavy sources (SolidModel.cpp: 94-137 s against 55 s; Coupler.cpp: 45 s
  # against 27 s at -O2 -g), and AddressSanitizer already stops null and out-of-object accesses.
  set(systole_sanitizers -fsanitize=address,undefined -fno-sanitize=alignment,null,object-size)
  add_compile_options(${systole_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(${systole_sanitizers})
endif()

find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Catch2 2.13 REQUIRED)
# Debian's gmsh ships no CMake config: find it by hand and wrap it as gmsh::gmsh.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(gmsh::gmsh UNKNOWN IMPORTED)
set_target_properties(gmsh::gmsh PROPERTIES IMPORTED_LOCATION ${GMSH_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${GMSH_INCLUDE_DIR})

# The finite-element solvers' linear algebra and parallel I/O: Open MPI, PETSc (hypre, MUMPS),
# SuiteSparse CHOLMOD for the fast direct solve on one rank, and parallel HDF5 for fields.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(suitesparse::cholmod UNKNOWN IMPORTED)
set_target_properties(suitesparse::cholmod PROPERTIES IMPORTED_LOCATION ${CHOLMOD_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${CHOLMOD_INCLUDE_DIR})
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "HDF5 found at ${HDF5_INCLUDE_DIRS} is not the parallel build: install libhdf5-openmpi-dev")
endif()

add_subdirectory(common)
add_subdirectory(coupler)
add_subdirectory(adapters)
add_subdirectory(fluid-solver)
add_subdirectory(solid-solver)
add_subdirectory(launcher)
add_subdirectory(rigid-solver)
add_subdirectory(bench)

enable_testing()
include(CTest)
add_subdirectory(tests)
