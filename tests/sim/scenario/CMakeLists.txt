add_subdirectory(plugins)
wmr_add_test(scenario_loader_test scenario_loader_test.cc wmr::scenario)
wmr_add_test(schema_test schema_test.cc wmr::scenario)
wmr_add_test(scenario_reference_test scenario_reference_test.cc wmr::scenario)
wmr_add_test(controller_registry_test controller_registry_test.cc wmr::execution)
wmr_add_test(yaml_reader_test yaml_reader_test.cc wmr::scenario yaml-cpp)
wmr_add_test(controller_plugin_library_test controller_plugin_library_test.cc wmr::execution
  ${CMAKE_DL_LIBS})
wmr_use_test_plugins(controller_plugin_library_test)
