# The Markdown pages: every relative link resolves (docs_markdown_links), and the README's
# Quick start and tour run as written (docs_readme_tour: it runs tools/wmrsim and the
# Python example, so it needs the Python module, as the tour does; about 40 s).
if(WMRSIM_PYTHON_MODULE)
  foreach(test markdown_links readme_tour)
    add_test(NAME docs_${test}
      COMMAND ${WMRSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py)
    set_tests_properties(docs_${test} PROPERTIES ENVIRONMENT
      "WMRSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};WMRSIM_BUILD_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
  set_tests_properties(docs_readme_tour PROPERTIES TIMEOUT 300)
endif()
