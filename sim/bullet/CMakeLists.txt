# What talks to Bullet: the multibody built from a robot model (urdf_multibody_builder),
# the ground world with its terrain, obstacles and friction patches (ground_world), the
# contact solver with isotropic Coulomb friction (coulomb_friction_solver, friction_disk)
# and the physics plant that drives it all. No YAML.
add_library(wmr_bullet
  coulomb_friction_solver.cc
  friction_disk.cc
  ground_world.cc
  physics_plant.cc
  urdf_multibody_builder.cc)
add_library(wmr::bullet ALIAS wmr_bullet)
target_link_libraries(wmr_bullet
  PUBLIC wmr::plant wmr::io wmr::robot wmr::drive wmr::world wmr::run PkgConfig::BULLET
  PRIVATE wmrsim_warnings)
