# The Python module `symaxis` (pybind11, one translation unit): built into
# ${CMAKE_BINARY_DIR}/python, so that `PYTHONPATH=build/python python3 -c "import symaxis"` works in
# the build tree, and installed by `cmake --install` into the site-packages folder of the prefix
# (SYMAXIS_PYTHON_INSTALL_DIR, relative to CMAKE_INSTALL_PREFIX). The module reuses the symaxis
# program's summary.json builder and transfer code (examples/Symmetry_axis_correspondence/symaxis/).
# The manual's page: doc/Symmetry_axis_correspondence/python.txt.

pybind11_add_module(symaxis_python MODULE symaxis_module.cpp)
set_target_properties(symaxis_python PROPERTIES
  OUTPUT_NAME symaxis
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")
target_include_directories(symaxis_python PRIVATE "${PROJECT_SOURCE_DIR}/examples/Symmetry_axis_correspondence")
target_link_libraries(symaxis_python PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_definitions(symaxis_python PRIVATE SYMAXIS_VERSION="${PROJECT_VERSION}")

# numpy is needed at run time (pybind11/numpy.h imports it): say so now rather than at import
execute_process(COMMAND "${PYTHON_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE symaxis_numpy_rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT symaxis_numpy_rc EQUAL 0)
  message(WARNING "The Python module symaxis needs numpy, which ${PYTHON_EXECUTABLE} lacks "
                  "(Debian: python3-numpy; or choose the interpreter with -DPYTHON_EXECUTABLE=...)")
endif()

set(SYMAXIS_PYTHON_INSTALL_DIR "lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/site-packages" CACHE STRING
    "Folder, relative to CMAKE_INSTALL_PREFIX, where cmake --install puts the Python module symaxis")
# OPTIONAL: an install of the headers alone (no build, e.g. the test install_and_consume) is no error
install(TARGETS symaxis_python LIBRARY DESTINATION "${SYMAXIS_PYTHON_INSTALL_DIR}" OPTIONAL)
message(STATUS "Python module symaxis: for ${PYTHON_EXECUTABLE} (Python ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}), "
               "in ${CMAKE_BINARY_DIR}/python, installed into <prefix>/${SYMAXIS_PYTHON_INSTALL_DIR}")
