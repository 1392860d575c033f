# Installs the package into a scratch prefix, then configures, builds and runs a consumer
# project that finds it with find_package(Symmetry_axis_correspondence).
file(REMOVE_RECURSE "${BUILD_DIR}")
set(prefix "${BUILD_DIR}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${BUILD_DIR}/package"
    -DSYMAXIS_BUILD_TESTS=OFF -DSYMAXIS_BUILD_EXAMPLES=OFF -DSYMAXIS_BUILD_BENCHMARKS=OFF
    -DCMAKE_INSTALL_PREFIX=${prefix})
run(${CMAKE_COMMAND} --install "${BUILD_DIR}/package")
if(NOT EXISTS "${prefix}/include/CGAL/Symmetry_axis_correspondence/read_input.h")
  message(FATAL_ERROR "headers were not installed")
endif()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/test/Symmetry_axis_correspondence/consumer"
    -B "${BUILD_DIR}/consumer" -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${BUILD_DIR}/consumer")
run("${BUILD_DIR}/consumer/consumer")
message(STATUS "consumer project built against the installed package and ran")
