# Runs check_map_files.py (CHECK) with the first of the interpreters PYTHONS ("|"-separated) that
# has numpy; prints "skipped: ..." (the test's skip expression) when none has.
#   MODE=check:      checks every map.txt under MAP_DIR, requiring the pinched surface's map to
#                    reach its split vertex.
#   MODE=corruption: the check must fail on copies of MAP_DIR/pinched_map (in OUT_DIR), each
#                    corrupted in one way, with the message naming the fault, and pass on the
#                    copy left as it is.
include("${CMAKE_CURRENT_LIST_DIR}/python_with_numpy.cmake")
if(python STREQUAL "")
  message("skipped: no python3 with numpy among '${PYTHONS}' (Debian: python3-numpy)")
  return()
endif()

# runs the check on ARGN; sets rc and out in the caller
function(run_check)
  execute_process(COMMAND "${python}" "${CHECK}" ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE text ERROR_VARIABLE text)
  set(rc "${code}" PARENT_SCOPE)
  set(out "${text}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "check")
  run_check("${MAP_DIR}" --require-split-vertex pinched_map --require-binary-ply camel_self)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_map_files.py failed (exit ${rc})")
  endif()
  return()
endif()

if(NOT MODE STREQUAL "corruption")
  message(FATAL_ERROR "MODE must be check or corruption, not '${MODE}'")
endif()
set(original "${MAP_DIR}/pinched_map")
file(STRINGS "${original}/map.txt" rows)
file(READ "${original}/summary.json" summary)
list(GET rows 0 first)
list(GET rows 1 second)
string(REGEX MATCH "^[0-9]+" first_id "${first}")
math(EXPR other_id "(${first_id} + 1) % 11")
list(LENGTH rows n)
math(EXPR last "${n} - 1")

# writes the copy CASE of the map (ROWS) and summary (JSON) in OUT_DIR, runs the check on it and
# requires exit EXPECTED_RC with output matching REGEX
function(expect_check case rows json expected_rc regex)
  set(dir "${OUT_DIR}/${case}")
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  string(REPLACE ";" "\n" text "${rows}")
  file(WRITE "${dir}/map.txt" "${text}\n")
  file(WRITE "${dir}/summary.json" "${json}")
  run_check("${dir}")
  if(NOT rc EQUAL ${expected_rc} OR NOT out MATCHES "${regex}")
    message(FATAL_ERROR "check_map_files.py on the copy '${case}': exit ${rc}, expected ${expected_rc} "
                        "with output matching '${regex}':\n${out}")
  endif()
  message(STATUS "${case}: exit ${rc} as expected")
endfunction()

expect_check(unchanged "${rows}" "${summary}" 0 "1 map.txt checked, all pass")
# the invalid id that a split vertex's copy without a file id gave (std::size_t(-1))
string(REGEX REPLACE "^[0-9]+" "18446744073709551615" bad "${first}")
set(copy ${rows})
list(REMOVE_AT copy 0)
list(INSERT copy 0 "${bad}")
expect_check(invalid_id "${copy}" "${summary}" 1
             "line 1: column 0 18446744073709551615 is not a vertex of the target")
# a valid vertex, but not the corner of largest weight of the row's face
string(REGEX REPLACE "^[0-9]+" "${other_id}" bad "${first}")
set(copy ${rows})
list(REMOVE_AT copy 0)
list(INSERT copy 0 "${bad}")
expect_check(wrong_corner "${copy}" "${summary}" 1 "line 1: column 0 ${other_id} is .*not the corner of largest weight")
# weights that do not sum to 1
string(REGEX REPLACE "^([0-9]+ [0-9]+) .*" "\\1 0.5 0.5 0.5" bad "${second}")
set(copy ${rows})
list(REMOVE_AT copy 1)
list(INSERT copy 1 "${bad}")
expect_check(weights "${copy}" "${summary}" 1 "line 2: weights 0.5 0.5 0.5 are not in \\[0, 1\\] summing to 1")
# a row missing
set(copy ${rows})
list(REMOVE_AT copy ${last})
expect_check(missing_row "${copy}" "${summary}" 1 "${last} rows, the source file has ${n} vertices")
# summary.json: an axis correspondence outside the target
string(JSON bad SET "${summary}" axis_correspondences 0 1 "11")
expect_check(summary_id "${rows}" "${bad}" 1 "axis_correspondences\\[0\\] = .* is not a source and a target vertex")
