# systole-bench-solid: solid-fe against CalculiX (ccx) on one Hex8 tube-wall mesh, static, geometrically
# nonlinear, internal pressure: time per Newton iteration, total time, peak memory, agreement with
# Lamé and with each other, and the linear-solver choice for solid-fe. `scripts/bench solid`.
add_executable(systole-bench-solid main.cpp TubeMesh.cpp ChildProcess.cpp)
target_link_libraries(systole-bench-solid PRIVATE systole_fem)
target_include_directories(systole-bench-solid PRIVATE ${CMAKE_SOURCE_DIR})

# systole-bench-solid-flag: ms per solid-fe solve on the Turek–Hron flag as a coupled run asks for
# it (a few solves per window from its checkpoint), and the pieces of a Newton iteration.
# `scripts/bench solid-flag`.
if(TARGET systole_solid_fe)
  add_executable(systole-bench-solid-flag FlagMain.cpp)
  target_link_libraries(systole-bench-solid-flag PRIVATE systole_solid_fe)
  target_compile_definitions(systole-bench-solid-flag PRIVATE SYSTOLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
