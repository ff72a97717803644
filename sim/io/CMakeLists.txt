# Files in and out: atomic writes, text reads, UTF-8 checks, number formatting, input
# errors. No dependencies: a run's own log and summary are in sim/outputs.
add_library(wmr_io
  atomic_file.cc
  file_descriptor_buffer.cc
  message_text.cc
  number_text.cc
  output_folder.cc
  text_file.cc
  utf8.cc
  warning.cc)
add_library(wmr::io ALIAS wmr_io)
target_include_directories(wmr_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_io PUBLIC cxx_std_20)
target_link_libraries(wmr_io PRIVATE wmrsim_warnings)
