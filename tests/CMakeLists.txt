include(Catch)

# Every test's time limit times this (the sanitizer build's tests run 2-3x slower).
set(SYSTOLE_TEST_TIMEOUT_FACTOR 1 CACHE STRING "factor on every test's timeout")

# Catch2's main, compiled once for every test executable.
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)

# systole_test(AREA LIBS <libs...> [LABELS <labels...>] [EXCLUDE <subfolders...>]): one executable
# per source area (tests/AREA mirrors the source folder AREA, e.g. fluid-solver/ns) from every .cpp
# below it but the EXCLUDEd subfolders (areas of their own), each TEST_CASE registered with ctest
# as AREA/<name>. The executable is test_<AREA with / and - as _>.
function(systole_test area)
  cmake_parse_arguments(arg "" "TIMEOUT" "LIBS;LABELS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  # participants/: helper executables of an area's tests, each with its own main().
  list(FILTER sources EXCLUDE REGEX "/participants/")
  foreach(sub ${arg_EXCLUDE})
    list(FILTER sources EXCLUDE REGEX "/tests/${area}/${sub}/")
  endforeach()
  if(NOT sources)
    return()
  endif()
  string(REGEX REPLACE "[-/]" "_" target "test_${area}")
  add_executable(${target} ${sources} $<TARGET_OBJECTS:catch_main>)
  target_link_libraries(${target} PRIVATE Catch2::Catch2 ${arg_LIBS})
  target_compile_definitions(${target} PRIVATE
    SYSTOLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SYSTOLE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT arg_LABELS)
    set(arg_LABELS unit)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  math(EXPR arg_TIMEOUT "${arg_TIMEOUT} * ${SYSTOLE_TEST_TIMEOUT_FACTOR}")
  catch_discover_tests(${target} TEST_PREFIX "${area}/"
    PROPERTIES LABELS "${arg_LABELS}" TIMEOUT ${arg_TIMEOUT})
endfunction()

systole_test(common LIBS systole_common systole_tube Eigen3::Eigen EXCLUDE fem)
systole_test(coupler LIBS systole_coupler_core gmsh::gmsh)
systole_test(adapters LIBS systole_adapter systole_coupler_core)
# The C API's coupled test drives a participant written in C, compiled as C.
target_sources(test_adapters PRIVATE adapters/c_participant.c)
systole_test(fluid-solver/model LIBS systole_fluid_models)
systole_test(solid-solver/model LIBS systole_solid_models)
systole_test(launcher LIBS systole_launcher_core)
systole_test(rigid-solver/model LIBS systole_rigid_models)
# Integration cases bound each process they start themselves (runToEnd); ctest's bound only
# catches a hung test binary, so it must exceed theirs: the tube's tolerance sweep (two runs of
# up to 240 s each) took 105 s alone under the CI sanitizers on this machine, over 120 s at -j2.
systole_test(integration LIBS systole_coupler_core systole_fluid_models systole_solid_models
  systole_launcher_core LABELS integration TIMEOUT 480)
systole_test(stability LIBS systole_coupler_core systole_fluid_models systole_launcher_core LABELS stability)

# Transport (issue 8): the transport-independent integration cases ([transport]) once more over
# Unix-domain sockets and once more over MPI ports. Open MPI refuses to run as root without the
# two ALLOW variables (harmless otherwise).
if(TARGET test_integration)
  math(EXPR transport_timeout "120 * ${SYSTOLE_TEST_TIMEOUT_FACTOR}")
  # EXTRA_ARGS (Catch's --name, cosmetic) tells the two apart: Catch.cmake names its files by a
  # hash of TEST_SPEC and EXTRA_ARGS only, so the second registration would replace the first.
  catch_discover_tests(test_integration TEST_SPEC "[transport]" TEST_PREFIX "integration/unix/"
    EXTRA_ARGS --name unix
    PROPERTIES LABELS integration TIMEOUT ${transport_timeout} ENVIRONMENT "SYSTOLE_TEST_TRANSPORT=unix")
  # One mpi-port case at a time (RESOURCE_LOCK): with Open MPI 4.1.4, two runs whose couplers
  # and participants start at the same moment on one machine hang in MPI_Comm_connect or
  # MPI_Finalize (measured: 7 of 12 simultaneous runs failed, 0 of 8 runs alone under the same load).
  catch_discover_tests(test_integration TEST_SPEC "[transport]" TEST_PREFIX "integration/mpi-port/"
    PROPERTIES LABELS integration TIMEOUT ${transport_timeout} RESOURCE_LOCK mpi-port
    ENVIRONMENT "SYSTOLE_TEST_TRANSPORT=mpi-port;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # Across hosts (issue 8): network namespaces as hosts. Hidden ([.hosts]) from the run above;
  # here on their own, reporting SKIP (exit 77) where the machine lets no test make namespaces.
  catch_discover_tests(test_integration TEST_SPEC "[hosts]" TEST_PREFIX "integration/hosts/"
    PROPERTIES LABELS integration TIMEOUT ${transport_timeout} SKIP_RETURN_CODE 77)
  # The shipped FSI scenes at full size (tagged [.long]): minutes to two hours each, label long.
  catch_discover_tests(test_integration TEST_SPEC "[long]" TEST_PREFIX "integration/long/"
    EXTRA_ARGS --name long PROPERTIES LABELS long TIMEOUT 10800)
endif()

# Process-level tests run the real executables: build them first.
foreach(t test_integration test_stability)
  if(TARGET ${t})
    add_dependencies(${t} systole systole-coupler systole-fluid systole-solid systole-rigid
      systole-rigid-pressure-dummy systole-dummy-cpp systole-dummy-c)
  endif()
endforeach()

# Finite-element areas (each guarded so a tree without them still configures). The owner of each
# area edits only its own block.
if(TARGET systole_fem)
  systole_test(common/fem LIBS systole_fem)
  if(TARGET test_common_fem)
    target_include_directories(test_common_fem PRIVATE ${HDF5_C_INCLUDE_DIRS})
    target_link_libraries(test_common_fem PRIVATE ${HDF5_C_LIBRARIES})
  endif()
endif()
if(TARGET systole_solid_fe)
  systole_test(solid-solver/fe LIBS systole_solid_fe)
  if(TARGET test_solid_solver_fe)
    # Fine-mesh and long-time solid cases (tagged [.long], minutes each): label long, not in CI.
    catch_discover_tests(test_solid_solver_fe TEST_SPEC "[long]" TEST_PREFIX "solid-solver/fe-long/"
      EXTRA_ARGS --name long PROPERTIES LABELS long TIMEOUT 3600)
  endif()
  if(TARGET test_solid_solver_fe AND TARGET systole-solid)
    add_dependencies(test_solid_solver_fe systole-solid) # StandaloneTest runs the executable
    # CoupledTest: `systole run` with the coupler and a participant writing a prescribed pressure.
    add_executable(systole-test-pressure-writer solid-solver/fe/participants/pressure_writer.cpp)
    target_link_libraries(systole-test-pressure-writer PRIVATE systole_adapter systole_common)
    add_dependencies(test_solid_solver_fe systole systole-coupler systole-test-pressure-writer)
  endif()
endif()
if(TARGET systole_fluid_ns)
  systole_test(fluid-solver/ns LIBS systole_fluid_ns)
  if(TARGET test_fluid_solver_ns)
    # Cases tagged [.long] are hidden from the unit run above and registered here, label long.
    catch_discover_tests(test_fluid_solver_ns TEST_SPEC "[long]" TEST_PREFIX "fluid-solver/ns-long/"
      PROPERTIES LABELS long TIMEOUT 900)
    # ExecutableTest runs the real systole-fluid.
    if(TARGET systole-fluid)
      add_dependencies(test_fluid_solver_ns systole-fluid)
    endif()
  endif()
endif()

# A participant only the three-participant integration test uses.
add_executable(systole-test-ring-dummy integration/participants/ring_dummy.cpp)
target_link_libraries(systole-test-ring-dummy PRIVATE systole_adapter systole_common)
if(TARGET test_integration)
  add_dependencies(test_integration systole-test-ring-dummy)
endif()

# The prescribed-wall "solid" of the coupled navier-stokes test (FluidCoupledTest.cpp).
add_executable(systole-test-wall-dummy integration/participants/wall_dummy.cpp)
target_link_libraries(systole-test-wall-dummy PRIVATE systole_adapter systole_common)
if(TARGET test_integration)
  add_dependencies(test_integration systole-test-wall-dummy)
endif()

# Production functions stay readable in one sitting: none over 80 lines (issue 16).
add_test(NAME lint/function-length COMMAND ${CMAKE_SOURCE_DIR}/scripts/function-lengths)
set_tests_properties(lint/function-length PROPERTIES LABELS unit TIMEOUT 60)
