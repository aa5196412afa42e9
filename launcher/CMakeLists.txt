# Quantities of interest: reductions of a run's time series and their comparison with references
# (`systole run`, `systole quantities`; `systole study` is to reuse them). Pure functions on
# vectors plus the scene's output.quantities, no processes.
file(GLOB quantities_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quantities/*.cpp)
add_library(systole_quantities STATIC ${quantities_sources})
target_include_directories(systole_quantities PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(systole_quantities PUBLIC systole_scene)

# The launcher: `systole check|run|quantities SCENE`. All logic in a library so tests drive it with
# fake processes; main.cpp only parses the command line.
file(GLOB launcher_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM launcher_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(systole_launcher_core STATIC ${launcher_sources})
target_include_directories(systole_launcher_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(systole_launcher_core PUBLIC systole_scene systole_quantities)

add_executable(systole main.cpp)
target_link_libraries(systole PRIVATE systole_launcher_core)
