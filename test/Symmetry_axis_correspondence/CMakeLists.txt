# One GoogleTest binary for all suites (each test_*.cpp is a suite): few links, shared PCH.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SYMAXIS_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(SYMAXIS_SANITIZE)
  # The sanitizer pass covers the unit suites on small generated meshes: readers and their
  # errors, geodesics, evaluation, flattening and Moebius maps, assignment, and the whole method
  # on one small pair (test_small_pipeline.cpp). An instrumented CGAL translation unit takes 3
  # to 10 minutes to build (those that instantiate the whole pipeline the longest) and the
  # pipeline suites (wrap, intrinsic symmetry, whole method) run for minutes under ASan, so
  # those, and the compile-time genericity check (Polyhedron_3), run in the Release pass only.
  set(SYMAXIS_TEST_SOURCES)
  foreach(suite input geodesics evaluation conformal axis_features small_pipeline)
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

# The table of bad (and good but nasty) input files of bad_inputs.h, written to a folder with a
# manifest.tsv (symaxis_write_bad_inputs DIR) for the robustness benchmark and the fuzz seed
# corpora; no CGAL in it, it builds in seconds.
add_executable(symaxis_write_bad_inputs write_bad_inputs.cpp)
target_include_directories(symaxis_write_bad_inputs PRIVATE ${PROJECT_SOURCE_DIR}/include)
add_dependencies(symaxis_tests symaxis_write_bad_inputs) # built whenever the tests are
# Every entry is also a seed of its format's fuzz target (fuzz/corpus/fuzz_read_<ext>/).
add_test(NAME bad_inputs_in_fuzz_corpus
  COMMAND ${CMAKE_COMMAND} -DWRITER=$<TARGET_FILE:symaxis_write_bad_inputs>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_inputs -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus
    -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/check_seed_corpus.cmake)
set_tests_properties(bad_inputs_in_fuzz_corpus PROPERTIES TIMEOUT 60)

# The package's architecture floors on the source tree (include order, header sizes, defaults
# read in settings readers only, the examples on the public API), and a proof that it can fail.
set(SYMAXIS_STRUCTURE_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/structure/check_package_structure.cmake")
add_test(NAME package_structure
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${SYMAXIS_STRUCTURE_CHECK})
add_test(NAME package_structure_detects_violations
  COMMAND ${CMAKE_COMMAND} -DCHECK=${SYMAXIS_STRUCTURE_CHECK}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/structure
    -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_detects_violations.cmake)
set_tests_properties(package_structure package_structure_detects_violations
  PROPERTIES TIMEOUT 60 LABELS structure)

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
  set_tests_properties(symaxis_cli PROPERTIES TIMEOUT 300 LABELS cli FIXTURES_SETUP symaxis_cli_outputs)
  # every command's --help: exit 0, every option listed is accepted, and is in the manual's page
  # on the program
  find_program(SYMAXIS_HELP_PYTHON3 python3)
  if(SYMAXIS_HELP_PYTHON3)
    add_test(NAME symaxis_cli_help
      COMMAND ${SYMAXIS_HELP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_help.py $<TARGET_FILE:symaxis>
              --manual ${CMAKE_SOURCE_DIR}/doc/Symmetry_axis_correspondence/symaxis.txt)
    set_tests_properties(symaxis_cli_help PROPERTIES TIMEOUT 300 LABELS cli)
  endif()
  # a run ended by a signal while it writes leaves every output whole or absent
  add_test(NAME symaxis_interrupted_outputs
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_interrupted_outputs.py $<TARGET_FILE:symaxis>
            /usr/share/doc/libcgal-dev/data.tar.gz ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupted)
  set_tests_properties(symaxis_interrupted_outputs PROPERTIES TIMEOUT 600 LABELS cli SKIP_REGULAR_EXPRESSION "skipped: ")
  # symaxis batch: batch.csv read field by field, the maps against symaxis map's and across job
  # counts, failed pairs, a second run, a run killed with SIGKILL and started again
  add_test(NAME symaxis_batch
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_batch.py $<TARGET_FILE:symaxis>
            /usr/share/doc/libcgal-dev/data.tar.gz ${CMAKE_CURRENT_BINARY_DIR}/cli_batch)
  set_tests_properties(symaxis_batch PROPERTIES TIMEOUT 600 LABELS cli SKIP_REGULAR_EXPRESSION "skipped: ")
  # the Slurm recipe (scripts/slurm) on a one-node Slurm that the test starts and stops (as root)
  add_test(NAME symaxis_slurm
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_slurm.py $<TARGET_FILE:symaxis>
            /usr/share/doc/libcgal-dev/data.tar.gz ${CMAKE_SOURCE_DIR}/scripts/slurm/submit_batch.sh
            ${CMAKE_CURRENT_BINARY_DIR}/cli_slurm)
  set_tests_properties(symaxis_slurm PROPERTIES TIMEOUT 600 LABELS "cli;slurm" SKIP_REGULAR_EXPRESSION "skipped: "
    RUN_SERIAL TRUE)
endif()

# The map.txt and summary.json files that symaxis_cli writes, read as a user would (python3 and
# numpy: check_map_files.py) and checked field by field against the mesh files; and the proof
# that the check fails on corrupted copies. Both are skipped when no python3 with numpy is found.
if(TARGET symaxis)
  find_program(SYMAXIS_PYTHON3 python3)
  # the interpreters tried, the first that has numpy used (Debian's has python3-numpy)
  set(SYMAXIS_MAP_CHECK ${CMAKE_COMMAND} "-DPYTHONS=${SYMAXIS_PYTHON3}|/usr/bin/python3"
    -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/cli/check_map_files.py -DMAP_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
    -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_corrupted_maps)
  add_test(NAME symaxis_map_files
    COMMAND ${SYMAXIS_MAP_CHECK} -DMODE=check -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_map_check.cmake)
  add_test(NAME symaxis_map_files_detects_corruption
    COMMAND ${SYMAXIS_MAP_CHECK} -DMODE=corruption -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_map_check.cmake)
  # every JSON file symaxis_cli writes, against the schemas of the manual (Debian's python3-jsonschema)
  add_test(NAME symaxis_json_schemas
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_json_outputs.py
            ${CMAKE_SOURCE_DIR}/doc/Symmetry_axis_correspondence/schemas ${CMAKE_CURRENT_BINARY_DIR}/cli
            --require summary,axes,alignment,eval,quality)
  set_tests_properties(symaxis_json_schemas PROPERTIES
    TIMEOUT 300 LABELS cli FIXTURES_REQUIRED symaxis_cli_outputs SKIP_REGULAR_EXPRESSION "skipped: ")
  set_tests_properties(symaxis_map_files symaxis_map_files_detects_corruption PROPERTIES
    TIMEOUT 300 LABELS cli FIXTURES_REQUIRED symaxis_cli_outputs SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# symaxis transfer on generated meshes with a known map (check_transfer.py): every output read
# back with numpy against the known values, the error cases, and the proof that the check fails
# on corrupted outputs. Skipped when no python3 with numpy is found.
if(TARGET symaxis)
  find_program(SYMAXIS_PYTHON3 python3)
  add_test(NAME symaxis_transfer
    COMMAND ${CMAKE_COMMAND} -DSYMAXIS=$<TARGET_FILE:symaxis> "-DPYTHONS=${SYMAXIS_PYTHON3}|/usr/bin/python3"
      -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/cli/check_transfer.py -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_transfer
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_transfer_test.cmake)
  set_tests_properties(symaxis_transfer PROPERTIES TIMEOUT 300 LABELS cli SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# The pictures of --png read back pixel by pixel (check_pictures.py, Debian's python3 and numpy):
# the axis seen along the symmetry plane on a generated body that the view along the least
# extent shows edge-on, the tube and feature spheres of camel -> cow's axes.png, the labels.
# Skipped when f3d or xvfb-run is missing.
if(TARGET symaxis)
  add_test(NAME symaxis_pictures
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_pictures.py $<TARGET_FILE:symaxis>
            ${CMAKE_CURRENT_BINARY_DIR}/cli_pictures)
  set_tests_properties(symaxis_pictures PROPERTIES TIMEOUT 300 LABELS cli SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# The C++ snippet of README.md, compiled and run (test readme_snippet).
add_subdirectory(readme)

# The Python module symaxis (python/), with pytest (Debian's python3-pytest), label python: its maps,
# axes, transfers and evaluations against the symaxis program on generated meshes (python_module),
# its errors (python_errors), SCAPE mesh000 -> mesh001 from the shared data (python_scape, skipped
# when absent) and the example map_and_plot.py on CGAL's camel and cow (python_example). Not in
# the sanitizer pass, which builds the unit suites only.
if(TARGET symaxis_python AND NOT SYMAXIS_SANITIZE)
  set(SYMAXIS_PYTEST_ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1"
    "SYMAXIS_DEFAULT_DATA_DIR=${SYMAXIS_DATA_DIR}" "SYMAXIS_TEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/python"
    "SYMAXIS_BINARY_DIR=${CMAKE_BINARY_DIR}" "CMAKE_COMMAND=${CMAKE_COMMAND}")
  if(TARGET symaxis)
    list(APPEND SYMAXIS_PYTEST_ENVIRONMENT "SYMAXIS_EXECUTABLE=$<TARGET_FILE:symaxis>")
  endif()
  foreach(suite module errors scape example)
    add_test(NAME python_${suite}
      COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "${SYMAXIS_PYTEST_ENVIRONMENT}" SKIP_REGULAR_EXPRESSION "(^|\n)[0-9]+ skipped in [0-9.]+s")
  endforeach()
endif()
