# systole-bench-transport: one coupling exchange (Advance out, Step back) over TCP loopback and MPI
# ports against a plain socket / plain MPI ping-pong of the same bytes, 10^3 ... 10^6 vertices,
# and the solver-dummy run (1000 windows x 2 iterations) per transport. `scripts/bench transport`.
add_executable(systole-bench-transport main.cpp Exchange.cpp)
target_link_libraries(systole-bench-transport PRIVATE systole_common)
add_dependencies(systole-bench-transport systole systole-coupler systole-dummy-cpp systole-dummy-c)
