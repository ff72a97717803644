# Files in and out: atomic writes, text reads, UTF-8 checks, number formatting, input
# errors (no dependencies) ...
add_library(wmr_io
  atomic_file.cc
  file_descriptor_buffer.cc
  number_text.cc
  output_folder.cc
  text_file.cc
  utf8.cc)
add_library(wmr::io ALIAS wmr_io)
target_include_directories(wmr_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_io PUBLIC cxx_std_20)
target_link_libraries(wmr_io PRIVATE wmrsim_warnings)

# ... and a run's log and summary, which read the run loop's records.
add_library(wmr_run_outputs
  log_recorder.cc
  log_row.cc
  log_writer.cc
  summary_writer.cc)
add_library(wmr::run_outputs ALIAS wmr_run_outputs)
target_link_libraries(wmr_run_outputs
  PUBLIC wmr::io wmr::run
  PRIVATE nlohmann_json::nlohmann_json wmrsim_warnings)
