# The robot in Bullet: URDF model and multibody builder, ground, DC motors, wheel-speed
# drivers and the physics plant. No YAML.
add_library(wmr_bullet
  coulomb_friction_solver.cc
  dc_motor.cc
  disturbance_schedule.cc
  friction_disk.cc
  ground_world.cc
  motor_sizing.cc
  mesh_file.cc
  mesh_locator.cc
  physics_plant.cc
  robot_model.cc
  robot_model_cache.cc
  terrain_surface.cc
  urdf_document.cc
  urdf_multibody_builder.cc
  wheel_speed_driver.cc)
add_library(wmr::bullet ALIAS wmr_bullet)
target_link_libraries(wmr_bullet
  PUBLIC wmr::plant wmr::io PkgConfig::URDFDOM PkgConfig::BULLET
  # run: only its portable random draws (sim/run/portable_random.h), for the gusts
  PRIVATE wmr::run
  PRIVATE PkgConfig::TINYXML2 PkgConfig::ASSIMP wmrsim_warnings)
