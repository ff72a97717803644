wmr_add_test(wmrsim_cli_test wmrsim_cli_test.cc wmr::sim)
add_dependencies(wmrsim_cli_test wmrsim)
wmr_add_test(bad_input_test bad_input_test.cc wmr::sim)
add_dependencies(bad_input_test wmrsim)
# Reports and CI gates (check, JUnit, plots, compare); tinyxml2 reads the JUnit back.
find_package(tinyxml2 REQUIRED)
wmr_add_test(junit_report_test junit_report_test.cc wmr::tools tinyxml2::tinyxml2)
wmr_add_test(check_command_test check_command_test.cc wmr::tools tinyxml2::tinyxml2)
add_dependencies(check_command_test wmrsim)
wmr_add_test(run_plots_test run_plots_test.cc wmr::tools)
add_dependencies(run_plots_test wmrsim)
wmr_add_test(compare_command_test compare_command_test.cc wmr::tools)
add_dependencies(compare_command_test wmrsim)
wmr_add_test(sweep_test sweep_test.cc wmr::tools)
add_dependencies(sweep_test wmrsim)
# The README's copy-paste examples are the shipped files.
wmr_add_test(readme_example_test readme_example_test.cc wmr::run_outputs)
wmr_add_test(controller_plugin_command_test controller_plugin_command_test.cc wmr::tools
  tinyxml2::tinyxml2)
add_dependencies(controller_plugin_command_test wmrsim)
wmr_use_test_plugins(controller_plugin_command_test)
# Python laws named by scenarios, through the bridge the Python build makes.
if(WMRSIM_PYTHON_MODULE)
  wmr_add_test(python_law_command_test python_law_command_test.cc tinyxml2::tinyxml2)
  target_include_directories(python_law_command_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(python_law_command_test wmrsim)
  target_compile_definitions(bad_input_test PRIVATE WMRSIM_PYTHON_BRIDGE=1)
endif()
# Baseline comparison and HTML reports (tools/report/).
wmr_add_test(metric_comparison_test metric_comparison_test.cc wmr::tools)
wmr_add_test(html_text_test html_text_test.cc wmr::tools)
wmr_add_test(check_baseline_test check_baseline_test.cc wmr::tools tinyxml2::tinyxml2
  nlohmann_json::nlohmann_json)
add_dependencies(check_baseline_test wmrsim)
wmr_add_test(report_browser_test report_browser_test.cc wmr::tools)
target_include_directories(report_browser_test SYSTEM PRIVATE ${STB_IMAGE_INCLUDE_DIR})
add_dependencies(report_browser_test wmrsim)
# The render module: headless runs map no rendering library; frames keep their pixels.
wmr_add_test(render_module_test render_module_test.cc wmr::render)
add_dependencies(render_module_test wmrsim)
wmr_add_test(async_frame_recording_test async_frame_recording_test.cc wmr::tools)
# `cmake --install` of the built tree: the installed wmrsim runs from its prefix alone.
wmr_add_test(install_test install_test.cc wmr::tools)
target_compile_definitions(install_test PRIVATE WMRSIM_CMAKE_COMMAND="${CMAKE_COMMAND}"
  WMRSIM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(install_test wmrsim)
