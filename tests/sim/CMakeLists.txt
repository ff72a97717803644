# loop, scenario and outputs
wmr_add_test(robot_model_test robot_model_test.cc wmr::sim)
wmr_add_test(scenario_loader_test scenario_loader_test.cc wmr::sim)
wmr_add_test(kinematic_run_test kinematic_run_test.cc wmr::sim)
wmr_add_test(encoder_model_test encoder_model_test.cc wmr::sim)
# physics (Bullet)
