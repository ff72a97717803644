# The wmrsim command line: one file per subcommand.
add_library(wmr_tools
  exit_codes.cc
  run_command.cc
  stop_on_signal.cc)
add_library(wmr::tools ALIAS wmr_tools)
target_include_directories(wmr_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr_tools PUBLIC wmr::sim CLI11::CLI11 PRIVATE wmrsim_warnings)

add_executable(wmrsim wmrsim_main.cc)
target_link_libraries(wmrsim PRIVATE wmr::tools wmrsim_warnings)
