# One GoogleTest binary for all suites (each test_*.cpp is a suite): few links, shared PCH.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SYMAXIS_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(SYMAXIS_SANITIZE)
  # The sanitizer pass covers the unit suites on small generated meshes: readers and their
  # errors, geodesics, evaluation, flattening and Moebius maps, assignment. An instrumented CGAL
  # translation unit takes 3 to 10 minutes to build (the alignment suite, which instantiates the
  # whole axis extraction, the longest) and the pipeline suites (wrap, intrinsic symmetry, whole
  # method) run for minutes under ASan, so those, and the compile-time genericity check
  # (Polyhedron_3), run in the Release pass only.
  set(SYMAXIS_TEST_SOURCES)
  foreach(suite input geodesics evaluation conformal axis_features)
    list(APPEND SYMAXIS_TEST_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.cpp")
  endforeach()
endif()
add_executable(symaxis_tests ${SYMAXIS_TEST_SOURCES})
target_link_libraries(symaxis_tests PRIVATE CGAL::Symmetry_axis_correspondence GTest::gtest GTest::gtest_main)
target_precompile_headers(symaxis_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/pch.h")
target_compile_definitions(symaxis_tests PRIVATE
  SYMAXIS_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")
if(SYMAXIS_SANITIZE)
  target_compile_options(symaxis_tests PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(symaxis_tests PRIVATE -fsanitize=address,undefined)
endif()
# SYMAXIS_DATA_DIR in the environment overrides the configured folder.
gtest_discover_tests(symaxis_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SYMAXIS_BINARY_DIR=${CMAKE_BINARY_DIR}")

# The installed package can be found and linked by another project.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DCMAKE_COMMAND=${CMAKE_COMMAND}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600 LABELS install)

if(TARGET symaxis)
  add_test(NAME symaxis_cli COMMAND ${CMAKE_COMMAND}
    -DSYMAXIS=$<TARGET_FILE:symaxis>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_test.cmake)
  set_tests_properties(symaxis_cli PROPERTIES TIMEOUT 300 LABELS cli)
endif()
