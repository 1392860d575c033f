# Runs doxygen on a configured Doxyfile and fails when it reports any warning.
# Used by the test `doc_warnings` (top-level CMakeLists.txt):
#   cmake -DDOXYGEN=<doxygen> -DDOXYFILE=<Doxyfile> -DWARN_LOG=<its WARN_LOGFILE> -P check_doc_warnings.cmake
# It needs neither the compiled code nor the network.
foreach(var DOXYGEN DOXYFILE WARN_LOG)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_doc_warnings.cmake: ${var} is not set")
  endif()
endforeach()
get_filename_component(log_dir "${WARN_LOG}" DIRECTORY)
file(MAKE_DIRECTORY "${log_dir}")
file(REMOVE "${WARN_LOG}")
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed (exit ${status}):\n${out}\n${err}")
endif()
if(NOT EXISTS "${WARN_LOG}")
  message(FATAL_ERROR "doxygen wrote no warning log ${WARN_LOG}:\n${out}\n${err}")
endif()
file(READ "${WARN_LOG}" warnings)
string(STRIP "${warnings}" warnings)
if(NOT warnings STREQUAL "")
  string(REGEX MATCHALL "\n" lines "\n${warnings}")
  list(LENGTH lines count)
  message(FATAL_ERROR "doxygen reported ${count} warning line(s) (${WARN_LOG}):\n${warnings}")
endif()
message(STATUS "doxygen: no warnings (${DOXYFILE})")
