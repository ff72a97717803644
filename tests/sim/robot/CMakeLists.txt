wmr_add_test(mesh_locator_test mesh_locator_test.cc wmr::robot)
wmr_add_test(robot_model_test robot_model_test.cc wmr::robot)
# The conventions are checked on the multibody they build.
wmr_add_test(robot_model_conventions_test robot_model_conventions_test.cc wmr::bullet)
wmr_add_test(xacro_expression_test xacro_expression_test.cc wmr::robot)
wmr_add_test(xacro_expander_test xacro_expander_test.cc wmr::robot PkgConfig::TINYXML2)
wmr_add_test(xacro_robot_test xacro_robot_test.cc wmr::robot)
