# Model rigid-6dof: rigid bodies with Houbolt translation and Simo–Wong rotation, hinges, springs and
# stops. The model library is what the tests link; the executable wires it to a Participant.

file(GLOB rigid_model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(systole_rigid_models STATIC ${rigid_model_sources})
target_link_libraries(systole_rigid_models PUBLIC systole_common Eigen3::Eigen)

add_executable(systole-rigid main.cpp CoupledRun.cpp)
target_link_libraries(systole-rigid PRIVATE systole_rigid_models systole_adapter)

# The "fluid" of tests/integration/RigidCoupledTest.cpp: a pressure that depends analytically on
# the plate angle it reads back from the displacement.
add_executable(systole-rigid-pressure-dummy examples/pressure_dummy.cpp)
target_link_libraries(systole-rigid-pressure-dummy PRIVATE systole_rigid_models systole_adapter)
