# The wmrsim command line.
add_library(wmr_tools run_command.cc)
add_library(wmr::tools ALIAS wmr_tools)
target_include_directories(wmr_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr_tools PUBLIC wmr::sim PRIVATE wmrsim_warnings)

add_executable(wmrsim wmrsim_main.cc)
target_link_libraries(wmrsim PRIVATE wmr::tools CLI11::CLI11 wmrsim_warnings)
