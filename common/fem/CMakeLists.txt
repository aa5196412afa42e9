# Finite-element infrastructure shared by the solid (solid-fe) and fluid (ns) solvers: meshes read
# from gmsh, reference elements and quadrature, sparse assembly, linear solvers (PETSc, CHOLMOD),
# XDMF/HDF5 and watch-point output, mesh partitioning. Kept apart from systole_common so the
# coupler and the adapter never link the numerics stack.
# UMFPACK (LU for non-symmetric tangents) comes with libsuitesparse-dev like CHOLMOD.
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
file(GLOB fem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(systole_fem STATIC ${fem_sources})
target_include_directories(systole_fem PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(systole_fem PRIVATE ${HDF5_C_DEFINITIONS})
target_link_libraries(systole_fem PUBLIC systole_common Eigen3::Eigen gmsh::gmsh MPI::MPI_CXX
  PkgConfig::PETSC suitesparse::cholmod ${UMFPACK_LIBRARY} PRIVATE ${HDF5_C_LIBRARIES})
