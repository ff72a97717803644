# The wmrsim Python module, built to BUILD/python/wmrsim/ (PYTHONPATH=BUILD/python) with
# Debian's python3 and pybind11; skipped, with a message, when they are missing, and in
# sanitizer builds (an instrumented module cannot load into an uninstrumented python3).
if(WMRSIM_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "wmrsim: no Python module in a sanitizer build")
  return()
endif()
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, where python3-numpy lives
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module Development.Embed)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "wmrsim: no Python module nor bridge (needs python3-dev and pybind11-dev)")
  return()
endif()

set(WMRSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/wmrsim)
pybind11_add_module(wmrsim_python MODULE wmrsim_module.cc python_law.cc)
target_link_libraries(wmrsim_python PRIVATE wmr::execution wmr::tools)
set_target_properties(wmrsim_python PROPERTIES
  OUTPUT_NAME _wmrsim
  LIBRARY_OUTPUT_DIRECTORY ${WMRSIM_PYTHON_DIR})
configure_file(wmrsim/__init__.py ${WMRSIM_PYTHON_DIR}/__init__.py COPYONLY)
# `--target wmrsim` (tools/wmrsim, the README's first command) builds the module too, so
# that the README's Python example runs right after it.
add_dependencies(wmrsim wmrsim_python)

# The Python bridge, wmrsim-python.so (sim/scenario/python_law_bridge.h): the same Python
# laws for `controller: {type: python}` in `wmrsim`, which loads it with dlopen from its
# own folder (build tree and bin/ alike) only for such a scenario, so that no other run
# maps libpython. It embeds the interpreter and links no wmrsim library (the interface
# it implements is header-only).
add_library(wmrsim_python_bridge MODULE python_bridge_module.cc python_law.cc)
target_include_directories(wmrsim_python_bridge PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wmrsim_python_bridge PRIVATE pybind11::embed)
set_target_properties(wmrsim_python_bridge PROPERTIES
  PREFIX ""
  OUTPUT_NAME wmrsim-python
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(wmrsim wmrsim_python_bridge)  # `--target wmrsim` builds what type: python loads
install(TARGETS wmrsim_python_bridge LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
set(WMRSIM_PYTHON_MODULE ON PARENT_SCOPE)
set(WMRSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

# cmake --install: where Debian's python3 looks for packages.
include(GNUInstallDirs)
set(WMRSIM_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/wmrsim
    CACHE PATH "Where cmake --install puts the wmrsim Python package")
# From there the project's shared libraries are in lib/wmrsim/.
file(RELATIVE_PATH WMRSIM_PYTHON_TO_LIBS /${WMRSIM_PYTHON_INSTALL_DIR} /${WMRSIM_INSTALL_LIBDIR})
set_target_properties(wmrsim_python PROPERTIES INSTALL_RPATH "$ORIGIN/${WMRSIM_PYTHON_TO_LIBS}")
install(TARGETS wmrsim_python LIBRARY DESTINATION ${WMRSIM_PYTHON_INSTALL_DIR} OPTIONAL)
install(FILES wmrsim/__init__.py DESTINATION ${WMRSIM_PYTHON_INSTALL_DIR})
