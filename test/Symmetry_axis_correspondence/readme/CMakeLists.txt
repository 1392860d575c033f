# The C++ snippet of README.md, compiled and run: at configure time the one ```cpp block of
# README.md is written to the build tree (configure re-runs when README.md changes), built
# against the package and run by the test `readme_snippet` on CGAL's camel and cow, whose output
# and p2p.txt check_readme_snippet.cmake checks. Not in the sanitizer build, which builds the
# unit suites only: the snippet instantiates the whole pipeline.
if(SYMAXIS_SANITIZE)
  return()
endif()

set(readme "${PROJECT_SOURCE_DIR}/README.md")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${readme}")
file(READ "${readme}" text)
string(REGEX MATCHALL "(^|\n)```cpp[ \t]*\n" fences "${text}")
list(LENGTH fences count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "README.md has ${count} ```cpp blocks; the test readme_snippet compiles "
                      "exactly one (the C++ example), so keep one and mark other code ```sh, ```cmake...")
endif()
string(REGEX MATCH "(^|\n)```cpp[ \t]*\n" fence "${text}")
string(FIND "${text}" "${fence}" begin)
string(LENGTH "${fence}" length)
math(EXPR begin "${begin} + ${length}")
string(SUBSTRING "${text}" ${begin} -1 code)
string(FIND "${code}" "\n```" end)
if(end LESS 0)
  message(FATAL_ERROR "README.md: the ```cpp block is not closed")
endif()
math(EXPR end "${end} + 1")
string(SUBSTRING "${code}" 0 ${end} code)
set(snippet "${CMAKE_CURRENT_BINARY_DIR}/readme_snippet.cpp")
# written through a copy so that the program is rebuilt only when the snippet changes
file(WRITE "${snippet}.new" "// Extracted from README.md at configure time: edit README.md.\n${code}")
configure_file("${snippet}.new" "${snippet}" COPYONLY)

add_executable(readme_snippet "${snippet}")
target_link_libraries(readme_snippet PRIVATE CGAL::Symmetry_axis_correspondence)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(readme_snippet PRIVATE -Wall)
endif()

# CGAL's camel and cow: CGAL_DATA_DIR, the examples' extracted copy, or extracted here from
# Debian's libcgal-demo archive (the mechanism of examples/Symmetry_axis_correspondence)
set(meshes "")
set(archive "/usr/share/doc/libcgal-dev/data.tar.gz")
if(SYMAXIS_CGAL_DATA_ARCHIVE)
  set(archive "${SYMAXIS_CGAL_DATA_ARCHIVE}")
endif()
foreach(dir "${CGAL_DATA_DIR}/meshes" "${CMAKE_BINARY_DIR}/examples/Symmetry_axis_correspondence/cgal_data/data/meshes"
            "${CMAKE_CURRENT_BINARY_DIR}/cgal_data/data/meshes")
  if(NOT meshes AND EXISTS "${dir}/camel.off" AND EXISTS "${dir}/cow.off")
    set(meshes "${dir}")
  endif()
endforeach()
if(NOT meshes AND EXISTS "${archive}")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/cgal_data")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${archive}" data/meshes/camel.off data/meshes/cow.off
                  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/cgal_data" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(meshes "${CMAKE_CURRENT_BINARY_DIR}/cgal_data/data/meshes")
  endif()
endif()
if(NOT meshes)
  message(STATUS "readme_snippet: CGAL's camel.off and cow.off not found (install libcgal-demo); test not registered")
  return()
endif()

add_test(NAME readme_snippet
  COMMAND ${CMAKE_COMMAND} -DSNIPPET=$<TARGET_FILE:readme_snippet>
          -DA=${meshes}/camel.off -DB=${meshes}/cow.off
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_snippet_output
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippet.cmake)
set_tests_properties(readme_snippet PROPERTIES TIMEOUT 300 LABELS readme)
