wmr_add_test(scenario_loader_test scenario_loader_test.cc wmr::scenario)
