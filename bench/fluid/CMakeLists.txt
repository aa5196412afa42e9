# systole-bench-fluid: time per step and peak memory of systole's navier-stokes against
# OpenFOAM's pimpleFoam on the same tetrahedral pipe mesh, same Δt and tolerances.
# `scripts/bench fluid`.
if(TARGET systole_fluid_ns)
  add_executable(systole-bench-fluid main.cpp OpenFoamCase.cpp)
  target_link_libraries(systole-bench-fluid PRIVATE systole_fluid_ns)
endif()
# systole-bench-fluid-2d: ms per 2D Taylor–Hood solve of the flap and Turek–Hron scenes under a
# prescribed interface motion, per linear solver (coupled2d.cpp).
if(TARGET systole_fluid_ns)
  add_executable(systole-bench-fluid-2d coupled2d.cpp)
  target_link_libraries(systole-bench-fluid-2d PRIVATE systole_fluid_ns)
  target_compile_definitions(systole-bench-fluid-2d PRIVATE SYSTOLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
