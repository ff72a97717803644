# The Markdown pages: every relative link resolves (docs_markdown_links).
if(WMRSIM_PYTHON_MODULE)
  foreach(test markdown_links)
    add_test(NAME docs_${test}
      COMMAND ${WMRSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py)
    set_tests_properties(docs_${test} PROPERTIES ENVIRONMENT
      "WMRSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};WMRSIM_BUILD_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endif()
