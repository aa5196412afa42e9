# systole-bench-solid: solid-fe against CalculiX (ccx) on one Hex8 tube-wall mesh, static, geometrically
# nonlinear, internal pressure: time per Newton iteration, total time, peak memory, agreement with
# Lamé and with each other, and the linear-solver choice for solid-fe. `scripts/bench solid`.
add_executable(systole-bench-solid main.cpp TubeMesh.cpp ChildProcess.cpp)
target_link_libraries(systole-bench-solid PRIVATE gmsh::gmsh)
target_include_directories(systole-bench-solid PRIVATE ${CMAKE_SOURCE_DIR})
