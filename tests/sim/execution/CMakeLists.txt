wmr_add_test(kinematic_run_test kinematic_run_test.cc wmr::execution)
wmr_add_test(physics_closed_loop_test physics_closed_loop_test.cc wmr::execution)
wmr_add_test(sampled_path_run_test sampled_path_run_test.cc wmr::execution)
wmr_add_test(model_mismatch_run_test model_mismatch_run_test.cc wmr::execution)
