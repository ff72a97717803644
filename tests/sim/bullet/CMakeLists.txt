wmr_add_test(caster_mount_test caster_mount_test.cc wmr::bullet)
wmr_add_test(ground_world_test ground_world_test.cc wmr::bullet)
wmr_add_test(physics_plant_determinism_test physics_plant_determinism_test.cc wmr::bullet)
wmr_add_test(physics_plant_rest_test physics_plant_rest_test.cc wmr::bullet)
wmr_add_test(physics_plant_rolling_test physics_plant_rolling_test.cc wmr::bullet)
wmr_add_test(physics_plant_skid_test physics_plant_skid_test.cc wmr::bullet)
# Sized motors come from plant_factory's motors_for, as a scenario without motors: gets them.
wmr_add_test(physics_plant_small_robot_test physics_plant_small_robot_test.cc wmr::execution)
wmr_add_test(physics_plant_straight_line_test physics_plant_straight_line_test.cc wmr::bullet)
wmr_add_test(urdf_multibody_builder_test urdf_multibody_builder_test.cc wmr::bullet)
# Sized motors (plant_factory's motors_for), as in the small robot test.
wmr_add_test(physics_plant_disturbance_test physics_plant_disturbance_test.cc wmr::execution)
wmr_add_test(physics_plant_terrain_test physics_plant_terrain_test.cc wmr::execution)
wmr_add_test(coulomb_friction_solver_test coulomb_friction_solver_test.cc wmr::bullet)
wmr_add_test(friction_disk_test friction_disk_test.cc wmr::bullet)
wmr_add_test(joint_dynamics_test joint_dynamics_test.cc wmr::bullet)
wmr_add_test(friction_ellipse_test friction_ellipse_test.cc wmr::bullet)
# Runs a scenario (execute_run) to see a failed run's reason.
wmr_add_test(physics_plant_caster_load_test physics_plant_caster_load_test.cc wmr::execution)
