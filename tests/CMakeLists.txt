# GoogleTest suites, mirroring the source folders.
include(GoogleTest)

# wmr_add_test(NAME SOURCE LIBS...): one test binary per concept.
function(wmr_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main wmrsim_warnings)
  target_compile_definitions(${name} PRIVATE
    WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WMRSIM_BINARY="$<TARGET_FILE:wmrsim>")
  # A folder may label its tests (ctest -L LABEL) by setting WMR_TEST_LABELS first.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "${WMR_TEST_LABELS}")
endfunction()

add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(robustness)
add_subdirectory(tools)
add_subdirectory(validation)
add_subdirectory(bench)
add_subdirectory(docs)

# The Python module's tests (pytest under Debian's python3), when it is built.
if(WMRSIM_PYTHON_MODULE)
  add_test(NAME python_module
    COMMAND ${WMRSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WMRSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};WMRSIM_BINARY=$<TARGET_FILE:wmrsim>")
endif()
