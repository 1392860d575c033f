# The symaxis command-line program: the package's main example.
add_executable(symaxis symaxis.cpp)
target_link_libraries(symaxis PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_definitions(symaxis PRIVATE SYMAXIS_VERSION="${PROJECT_VERSION}")
install(TARGETS symaxis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The small examples, one idea each (not installed). Their default inputs are CGAL's own CC0
# meshes, found by CGAL::data_file_path("meshes/..."): in CGAL_DATA_DIR when CGAL's CMake found
# that folder, otherwise extracted at configure time from Debian's libcgal-demo archive into the
# build tree. The environment variable CGAL_DATA_DIR overrides the folder at run time.
set(SYMAXIS_EXAMPLES
  extract_symmetry_axes_example
  align_axes_example
  surface_map_example
  transfer_colors_example
  shrink_wrap_example)
set(SYMAXIS_EXAMPLE_MESHES camel.off cow.off blobby_3cc.off)
set(SYMAXIS_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "Debian's archive of CGAL's data (package libcgal-demo): the default inputs of the examples")

set(example_data_dir "")
if(CGAL_DATA_DIR AND EXISTS "${CGAL_DATA_DIR}/meshes/camel.off")
  set(example_data_dir "${CGAL_DATA_DIR}")
elseif(EXISTS "${SYMAXIS_CGAL_DATA_ARCHIVE}")
  set(extracted "${CMAKE_CURRENT_BINARY_DIR}/cgal_data")
  set(members)
  foreach(m ${SYMAXIS_EXAMPLE_MESHES})
    if(NOT EXISTS "${extracted}/data/meshes/${m}")
      list(APPEND members "data/meshes/${m}")
    endif()
  endforeach()
  if(members)
    file(MAKE_DIRECTORY "${extracted}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${SYMAXIS_CGAL_DATA_ARCHIVE}" ${members}
                    WORKING_DIRECTORY "${extracted}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(NOT rc EQUAL 0)
      message(STATUS "Examples: cannot extract ${members} from ${SYMAXIS_CGAL_DATA_ARCHIVE}")
    endif()
  endif()
  if(EXISTS "${extracted}/data/meshes/camel.off")
    set(example_data_dir "${extracted}/data")
  endif()
endif()
if(NOT example_data_dir)
  message(STATUS "Examples: CGAL's data not found (install libcgal-demo or set CGAL_DATA_DIR); "
                 "their default inputs are missing and their tests are not registered")
endif()

foreach(example ${SYMAXIS_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Symmetry_axis_correspondence)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${example} PRIVATE -Wall)
  endif()
  if(example_data_dir)
    target_compile_definitions(${example} PRIVATE CGAL_DATA_DIR="${example_data_dir}")
  endif()
endforeach()

# One test per example on its default inputs (a few seconds each in Release): exit status 0,
# the expected lines on stdout and non-empty output files; and EXIT_FAILURE with a message on a
# missing input file. The subdirectory is added before the top level enables testing.
if(SYMAXIS_BUILD_TESTS AND example_data_dir)
  enable_testing()
  set(check "${CMAKE_CURRENT_SOURCE_DIR}/check_example.cmake")
  function(symaxis_example_test example expect files)
    add_test(NAME ${example}
      COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:${example}>
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${example}_output
              "-DEXPECT=${expect}" "-DFILES=${files}" -P ${check})
    set_tests_properties(${example} PROPERTIES TIMEOUT 300 LABELS examples)
  endfunction()
  symaxis_example_test(extract_symmetry_axes_example
    "1 axis found.*extrinsic axis: quality [0-9.]+, length [0-9.]+" "axis.polylines.txt")
  symaxis_example_test(align_axes_example
    "axis 0 of the first surface with axis 0 of the second.*[1-9][0-9]* vertex pairs" "")
  symaxis_example_test(surface_map_example
    "method: .*confidence 0\\.[0-9]+.*wrote the map of 9770 vertices" "camel_to_cow.map.txt")
  symaxis_example_test(transfer_colors_example
    "2904 target vertices coloured" "camel.colored.ply,cow.colored.ply")
  symaxis_example_test(shrink_wrap_example
    "3 components.*wrap: [0-9]+ vertices, genus 0.*fit [0-9.]+% of the diagonal" "blobby_3cc_wrap.off")
endif()
