# The stepping loop, plants, feedback, scenario loading, logs and metrics.
add_library(wmr_sim
  # loop, scenario and outputs
  atomic_file.cc
  controller_factory.cc
  divergence_monitor.cc
  encoder_model.cc
  expectations.cc
  kinematic_plant.cc
  log_writer.cc
  metrics.cc
  odometry_estimator.cc
  plant_factory.cc
  robot_model.cc
  robot_model_cache.cc
  run_execution.cc
  run_loop.cc
  scenario_loader.cc
  summary_writer.cc
  text_file.cc
  trajectory_factory.cc
  utf8.cc
  yaml_reader.cc
  # sweeps
  sweep_loader.cc
  sweep_results.cc
  sweep_seed.cc
  # physics (Bullet)
  dc_motor.cc
  ground_world.cc
  physics_plant.cc
  urdf_multibody_builder.cc
  wheel_speed_driver.cc
)
add_library(wmr::sim ALIAS wmr_sim)
target_include_directories(wmr_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_sim PUBLIC cxx_std_20)
target_link_libraries(wmr_sim
  PUBLIC wmr::controller PkgConfig::URDFDOM PkgConfig::BULLET
  PUBLIC yaml-cpp
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::TINYXML2 wmrsim_warnings)
