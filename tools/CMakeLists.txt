# The wmrsim command line (cli/: one file per subcommand) and its reports (report/).
add_library(wmr_tools
  cli/async_frame_recording.cc
  cli/available_cpus.cc
  cli/check_command.cc
  cli/check_result_wire.cc
  cli/command_guard.cc
  cli/compare_command.cc
  cli/comparison_table.cc
  cli/executable_directory.cc
  cli/junit_report.cc
  cli/load_warnings.cc
  cli/merge_command.cc
  cli/mode_option.cc
  cli/plot_script.cc
  cli/process_per_task.cc
  cli/python_bridge_module.cc
  cli/reference_command.cc
  cli/render_module.cc
  cli/run_command.cc
  cli/run_files_written.cc
  cli/run_output_folder.cc
  cli/run_report.cc
  cli/run_with_frames.cc
  cli/shard_selection.cc
  cli/stop_on_signal.cc
  cli/sweep_command.cc
  cli/set_option.cc
  cli/sweep_progress.cc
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
  report/ran_scenario_report.cc
  report/svg_number.cc
  report/sweep_report_html.cc)
add_library(wmr::tools ALIAS wmr_tools)
target_include_directories(wmr_tools PUBLIC ${PROJECT_SOURCE_DIR})
# Rendering is not linked: tools/cli/render_module.h loads it (render/CMakeLists.txt).
target_link_libraries(wmr_tools
  PUBLIC wmr::sim CLI11::CLI11
  PRIVATE PkgConfig::TINYXML2 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} wmrsim_warnings)
# The plot scripts are installed to share/wmrsim/plots/; an installed wmrsim finds them
# there, relative to its own bin/, and a build-tree one in the source tree
# (cli/plot_script.h).
set(WMRSIM_PLOTS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/wmrsim/plots)
file(RELATIVE_PATH WMRSIM_PLOTS_FROM_BINARY "/${CMAKE_INSTALL_BINDIR}" "/${WMRSIM_PLOTS_INSTALL_DIR}")
set_source_files_properties(cli/plot_script.cc PROPERTIES COMPILE_DEFINITIONS
  "WMRSIM_PLOTS_FROM_BINARY=\"${WMRSIM_PLOTS_FROM_BINARY}\";WMRSIM_PLOTS_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/plots\"")
install(PROGRAMS plots/plot_run.py plots/plot_sweep.py plots/robustness_table.py
  DESTINATION ${WMRSIM_PLOTS_INSTALL_DIR} COMPONENT runtime)
install(FILES plots/sweep_csv.py DESTINATION ${WMRSIM_PLOTS_INSTALL_DIR} COMPONENT runtime)

add_executable(wmrsim cli/wmrsim_main.cc)
target_link_libraries(wmrsim PRIVATE wmr::tools wmrsim_warnings)
add_dependencies(wmrsim wmrsim_render_module)  # `--target wmrsim` builds what --frames loads
install(TARGETS wmrsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
