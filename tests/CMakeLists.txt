# GoogleTest suites, mirroring the source folders.
include(GoogleTest)

# wmr_add_test(NAME SOURCE LIBS...): one test binary per concept.
function(wmr_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main wmrsim_warnings)
  target_compile_definitions(${name} PRIVATE
    WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WMRSIM_BINARY="$<TARGET_FILE:wmrsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(bench)
