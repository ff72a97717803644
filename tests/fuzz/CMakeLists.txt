# libFuzzer targets (clang only): configure with -DWMRSIM_FUZZ=ON and clang++, see
# tools/dev/fuzz. The project's libraries get coverage instrumentation too.
foreach(target scenario_loader_fuzzer sweep_loader_fuzzer urdf_model_fuzzer)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE wmr::sim)
  target_compile_definitions(${target} PRIVATE WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
