# Model tube-wall-1d: the elastic tube wall as a pointwise tube law (common/tube). The model library
# is what tests link; main.cpp only wires it to a Participant.
file(GLOB solid_model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(systole_solid_models STATIC ${solid_model_sources})
target_link_libraries(systole_solid_models PUBLIC systole_tube systole_common)

# Model solid-fe: nonlinear finite-element elastodynamics on gmsh meshes (total Lagrangian).
file(GLOB solid_fe_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fe/*.cpp)
add_library(systole_solid_fe STATIC ${solid_fe_sources})
target_link_libraries(systole_solid_fe PUBLIC systole_fem)

add_executable(systole-solid main.cpp SolidFeParticipant.cpp TubeWallParticipant.cpp)
target_link_libraries(systole-solid PRIVATE systole_solid_models systole_solid_fe systole_adapter)
