wmr_add_test(summary_writer_test summary_writer_test.cc wmr::run_outputs nlohmann_json::nlohmann_json)
wmr_add_test(log_writer_test log_writer_test.cc wmr::execution)
