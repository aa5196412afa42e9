# Model tube-1d: quasi-1D incompressible flow in a compliant tube, as a partitioned fluid and as the
# monolithic reference (which substitutes the tube law, common/tube, shared with the solid's wall).
file(GLOB fluid_model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(systole_fluid_models STATIC ${fluid_model_sources})
target_link_libraries(systole_fluid_models PUBLIC systole_tube systole_common Eigen3::Eigen)

# Models navier-stokes and stokes (fluid-solver/ns).
add_subdirectory(ns)

add_executable(systole-fluid main.cpp NavierStokesParticipant.cpp Tube1dParticipant.cpp)
target_link_libraries(systole-fluid PRIVATE systole_fluid_models systole_fluid_ns systole_adapter)
