# Reference models written independently of Bullet and of wmrsim, to validate the
# physics against; their tests carry the label `validation` (ctest -L validation).
set(WMR_TEST_LABELS validation)
add_library(wmr_planar_reference STATIC planar_coulomb_model.cc planar_robots.cc)
add_library(wmr::planar_reference ALIAS wmr_planar_reference)
target_include_directories(wmr_planar_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_planar_reference PUBLIC cxx_std_20)
target_link_libraries(wmr_planar_reference PUBLIC Eigen3::Eigen PRIVATE wmrsim_warnings)

wmr_add_test(planar_coulomb_model_test planar_coulomb_model_test.cc wmr_planar_reference)

# Replays a wmrsim log's wheel speeds through the planar model (a tool, not a test).
add_executable(planar_replay planar_replay.cc)
target_link_libraries(planar_replay PRIVATE wmr_planar_reference wmrsim_warnings)

# wmrsim against the planar model, in process: the validation cases of the physics.
wmr_add_test(physics_validation_test physics_validation_test.cc wmr_planar_reference wmr::execution)

# The MuJoCo second opinion (tools/dev/validate), when libmujoco-dev is installed.
add_subdirectory(mujoco)
