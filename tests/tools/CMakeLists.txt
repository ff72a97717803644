wmr_add_test(wmrsim_cli_test wmrsim_cli_test.cc wmr::sim)
add_dependencies(wmrsim_cli_test wmrsim)
