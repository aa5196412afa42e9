# Shared by every process: logging, checked YAML settings, the wire protocol and its transports.
# common/fem (finite-element infrastructure, with PETSc and HDF5) and common/tube (the tube law of
# both tube models) are libraries of their own: the coupler and the adapter must not link them.
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER common_sources EXCLUDE REGEX "/common/(fem|tube)/")
add_library(systole_common STATIC ${common_sources})
target_include_directories(systole_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(systole_common PUBLIC yaml-cpp Boost::boost Threads::Threads)
# The mpi-port transport (common/transport/MpiPortChannel).
target_link_libraries(systole_common PUBLIC MPI::MPI_CXX)

add_subdirectory(tube)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fem/CMakeLists.txt)
  add_subdirectory(fem)
endif()
