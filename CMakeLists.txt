# Symmetry_axis_correspondence: a header-only CGAL add-on package.
cmake_minimum_required(VERSION 3.16)
project(Symmetry_axis_correspondence VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

option(SYMAXIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SYMAXIS_BUILD_EXAMPLES "Build the examples and the symaxis program" ON)
option(SYMAXIS_BUILD_BENCHMARKS "Build the benchmark drivers" ON)
option(SYMAXIS_SANITIZE "Build tests with AddressSanitizer and UBSan" OFF)
set(SYMAXIS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the shared benchmark meshes (tests that need it skip when it is absent)")

include(GNUInstallDirs)

find_program(SYMAXIS_CCACHE ccache)
if(SYMAXIS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SYMAXIS_CCACHE}")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

# The package itself: headers only.
add_library(Symmetry_axis_correspondence INTERFACE)
add_library(CGAL::Symmetry_axis_correspondence ALIAS Symmetry_axis_correspondence)
target_include_directories(Symmetry_axis_correspondence INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Symmetry_axis_correspondence INTERFACE
  CGAL::CGAL Eigen3::Eigen TBB::tbb Threads::Threads)
target_compile_definitions(Symmetry_axis_correspondence INTERFACE
  CGAL_EIGEN3_ENABLED CGAL_LINKED_WITH_TBB)
target_compile_features(Symmetry_axis_correspondence INTERFACE cxx_std_17)

include(cmake/Install.cmake)

if(SYMAXIS_BUILD_EXAMPLES)
  add_subdirectory(examples/Symmetry_axis_correspondence)
endif()
# The Python module `symaxis` (pybind11: Debian's pybind11-dev; python/CMakeLists.txt), ON when
# pybind11 is found. Built for Debian's /usr/bin/python3 (which has python3-numpy) unless
# PYTHON_EXECUTABLE says otherwise.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module symaxis")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
option(SYMAXIS_BUILD_PYTHON "Build the Python module symaxis (needs pybind11)" ${pybind11_FOUND})
if(SYMAXIS_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "SYMAXIS_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev), or -DSYMAXIS_BUILD_PYTHON=OFF")
  endif()
  add_subdirectory(python)
endif()
if(SYMAXIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Symmetry_axis_correspondence)
endif()
if(SYMAXIS_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/benchmark/Symmetry_axis_correspondence/CMakeLists.txt")
  add_subdirectory(benchmark/Symmetry_axis_correspondence)
endif()

# Reference manual and user manual: `cmake --build build --target doc` (needs Debian's doxygen;
# HTML in build/doc/html). The test `doc_warnings` (label `doc`) runs doxygen on its own copy of
# the Doxyfile and fails on any warning, e.g. an undocumented public entity; it needs no
# compiled code.
find_program(SYMAXIS_DOXYGEN doxygen)
if(SYMAXIS_DOXYGEN)
  set(SYMAXIS_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/doc/Symmetry_axis_correspondence")
  set(SYMAXIS_DOC_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/doc")
  configure_file("${SYMAXIS_DOC_SOURCE_DIR}/Doxyfile.in" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E make_directory "${SYMAXIS_DOC_OUTPUT}"
                    COMMAND ${SYMAXIS_DOXYGEN} "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
                    COMMAND ${CMAKE_COMMAND} -E echo "doxygen warnings: ${SYMAXIS_DOC_OUTPUT}/doxygen_warnings.log"
                    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" COMMENT "Building the manual (doc/html)"
                    VERBATIM)
  if(SYMAXIS_BUILD_TESTS)
    set(SYMAXIS_DOC_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/doc_test")
    configure_file("${SYMAXIS_DOC_SOURCE_DIR}/Doxyfile.in" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile_test" @ONLY)
    add_test(NAME doc_warnings
             COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${SYMAXIS_DOXYGEN}
                     -DDOXYFILE=${CMAKE_CURRENT_BINARY_DIR}/Doxyfile_test
                     -DWARN_LOG=${SYMAXIS_DOC_OUTPUT}/doxygen_warnings.log
                     -P ${SYMAXIS_DOC_SOURCE_DIR}/check_doc_warnings.cmake
             WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
    set_tests_properties(doc_warnings PROPERTIES LABELS doc TIMEOUT 300)
    set(SYMAXIS_DOC_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/doc")
  endif()
endif()
