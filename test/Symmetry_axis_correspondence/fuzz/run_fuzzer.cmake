# Runs a libFuzzer target on a fresh copy of its seed corpus in the build tree (the source tree
# is never written): cmake -DFUZZER=<binary> -DSEEDS=<seed folder> -DWORK_DIR=<folder>
# -DARGS=<libFuzzer options, ;-separated> -P run_fuzzer.cmake. Crashing inputs are left in
# WORK_DIR/artifacts/.
foreach(v FUZZER SEEDS WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${v}= is needed")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}/corpus")
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/artifacts")
file(GLOB seeds "${SEEDS}/*")
if(seeds)
  file(COPY ${seeds} DESTINATION "${WORK_DIR}/corpus")
endif()
execute_process(COMMAND "${FUZZER}" ${ARGS} -artifact_prefix=${WORK_DIR}/artifacts/ "${WORK_DIR}/corpus"
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${rc}); the input is in ${WORK_DIR}/artifacts/")
endif()
