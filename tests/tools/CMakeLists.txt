wmr_add_test(wmrsim_cli_test wmrsim_cli_test.cc wmr::sim)
add_dependencies(wmrsim_cli_test wmrsim)
wmr_add_test(bad_input_test bad_input_test.cc wmr::sim)
add_dependencies(bad_input_test wmrsim)
