# A run's log and summary: the log's columns (one table), the CSV writer, the in-memory
# recorder the Python module reads, summary.json. They read the run loop's records.
add_library(wmr_run_outputs
  log_columns.cc
  log_recorder.cc
  log_writer.cc
  summary_writer.cc)
add_library(wmr::run_outputs ALIAS wmr_run_outputs)
target_link_libraries(wmr_run_outputs
  PUBLIC wmr::io wmr::run
  PRIVATE nlohmann_json::nlohmann_json wmrsim_warnings)
