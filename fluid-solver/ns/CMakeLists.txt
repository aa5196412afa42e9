# Models navier-stokes and stokes: implicit incompressible ALE Navier–Stokes with Taylor–Hood or
# stabilized P1–P1 elements on gmsh meshes, mesh motion, and the PETSc linear solves.
file(GLOB fluid_ns_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(systole_fluid_ns STATIC ${fluid_ns_sources})
target_link_libraries(systole_fluid_ns PUBLIC systole_fem systole_common Eigen3::Eigen gmsh::gmsh
  PkgConfig::PETSC MPI::MPI_CXX suitesparse::cholmod)
target_include_directories(systole_fluid_ns PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(systole_fluid_ns PUBLIC ${HDF5_C_DEFINITIONS})
target_link_libraries(systole_fluid_ns PUBLIC ${HDF5_C_LIBRARIES})
