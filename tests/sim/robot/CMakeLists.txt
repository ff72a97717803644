wmr_add_test(mesh_locator_test mesh_locator_test.cc wmr::robot)
wmr_add_test(robot_model_test robot_model_test.cc wmr::robot)
# The conventions are checked on the multibody they build.
wmr_add_test(robot_model_conventions_test robot_model_conventions_test.cc wmr::bullet)
