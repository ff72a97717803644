# Scenario and sweep files: the declared schema, the YAML reader, the loaders and the
# registries of controllers and reference paths, the loader of controller plugins and the
# hook through which Python laws are loaded.
# yaml-cpp reads them (sim/robot uses it too, for xacro's load_yaml). Heightfield images are decoded with stb_image (Debian
# libstb-dev, header-only, on the default include path).
add_library(wmr_scenario
  builtin_controllers.cc
  builtin_trajectories.cc
  controller_plugin_library.cc
  python_law_bridge.cc
  height_map_file.cc
  scenario.cc
  scenario_loader.cc
  sample_file.cc
  scenario_reference.cc
  scenario_schema.cc
  scenario_schema_controller.cc
  scenario_schema_keys.cc
  scenario_schema_outputs.cc
  scenario_schema_robot.cc
  scenario_schema_world.cc
  schema.cc
  key_path.cc
  schema_reader.cc
  sweep_loader.cc
  sweep_results.cc
  sweep_seed.cc
  yaml_reader.cc)
add_library(wmr::scenario ALIAS wmr_scenario)
target_link_libraries(wmr_scenario
  PUBLIC wmr::bullet wmr::run wmr::run_outputs
  PRIVATE yaml-cpp wmrsim_warnings nlohmann_json::nlohmann_json wmrsim::controller_plugin
    ${CMAKE_DL_LIBS})
