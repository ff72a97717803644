# The wmrsim command line: one file per subcommand.
add_library(wmr_tools
  check_command.cc
  command_guard.cc
  compare_command.cc
  comparison_table.cc
  mode_option.cc
  exit_codes.cc
  junit_report.cc
  merge_command.cc
  pending_frame_recording.cc
  recorded_run.cc
  reference_command.cc
  plot_script.cc
  render_module.cc
  report/check_record.cc
  report/check_report.cc
  report/check_report_html.cc
  report/check_report_markdown.cc
  report/compare_report_html.cc
  report/comparison_text.cc
  report/csv_fields.cc
  report/heat_map_svg.cc
  report/html_page.cc
  report/html_text.cc
  report/log_trajectory.cc
  report/metric_comparison.cc
  report/metric_direction.cc
  report/path_svg.cc
  report/svg_number.cc
  report/sweep_report_html.cc
  run_command.cc
  run_folder.cc
  run_report.cc
  shard_selection.cc
  stop_on_signal.cc
  sweep_command.cc
  sweep_progress.cc)
add_library(wmr::tools ALIAS wmr_tools)
target_include_directories(wmr_tools PUBLIC ${PROJECT_SOURCE_DIR})
# Rendering is not linked: tools/render_module.h loads it (render/CMakeLists.txt).
target_link_libraries(wmr_tools
  PUBLIC wmr::sim CLI11::CLI11
  PRIVATE PkgConfig::TINYXML2 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} wmrsim_warnings)
# The plot script is found in the source tree (WMRSIM_PLOT_SCRIPT overrides it).
set_source_files_properties(plot_script.cc PROPERTIES COMPILE_DEFINITIONS
  "WMRSIM_PLOT_SCRIPT_DEFAULT=\"${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py\"")

add_executable(wmrsim wmrsim_main.cc)
target_link_libraries(wmrsim PRIVATE wmr::tools wmrsim_warnings)
add_dependencies(wmrsim wmrsim_render_module)  # `--target wmrsim` builds what --frames loads
install(TARGETS wmrsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
