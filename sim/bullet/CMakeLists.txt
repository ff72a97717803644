# What talks to Bullet: the multibody built from a robot model (urdf_multibody_builder),
# the ground world with its terrain, obstacles and friction patches (ground_world; its
# robot-against-ground collision detection without the generic pipeline,
# robot_ground_collision), the
# contact solver with isotropic Coulomb friction (coulomb_friction_solver, friction_disk;
# the multibodies' mass matrices its contact rows use, multibody_mass_matrix),
# the fixed casters' sprung mounts (caster_mount)
# and the physics plant, made of a component per job: the drive train's torques
# (wheel_actuation), the URDF's joint damping and friction (joint_dynamics), disturbance
# wrenches, the frame that turns with the robot
# (heading_frame), the initial placement (robot_placement) and the state read off after
# each step (plant_state_readout). No YAML.
add_library(wmr_bullet
  caster_mount.cc
  coulomb_friction_solver.cc
  disturbance_wrenches.cc
  friction_disk.cc
  friction_ellipse.cc
  ground_world.cc
  heading_frame.cc
  joint_dynamics.cc
  multibody_mass_matrix.cc
  physics_plant.cc
  plant_state_readout.cc
  robot_ground_collision.cc
  robot_placement.cc
  support_loads.cc
  urdf_multibody_builder.cc
  wheel_actuation.cc)
add_library(wmr::bullet ALIAS wmr_bullet)
target_link_libraries(wmr_bullet
  PUBLIC wmr::plant wmr::io wmr::robot wmr::drive wmr::world wmr::run PkgConfig::BULLET
  PRIVATE wmrsim_warnings)
