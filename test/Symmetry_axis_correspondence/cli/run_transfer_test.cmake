# Drives `symaxis transfer` (SYMAXIS) on the inputs that check_transfer.py (CHECK) generates in
# WORK_DIR: an ellipsoid, a deformed copy with permuted vertex ids and the known map between
# them, per-vertex labels, scalars and texture coordinates. Every output is checked against the
# known map's values by CHECK, run with the first of the interpreters PYTHONS ("|"-separated)
# that has numpy; prints "skipped: ..." (the test's skip expression) when none has. Then the
# error cases (exit codes and messages are a contract), and the proof that the check fails on a
# corrupted output.
include("${CMAKE_CURRENT_LIST_DIR}/python_with_numpy.cmake")
if(python STREQUAL "")
  message("skipped: no python3 with numpy among '${PYTHONS}' (Debian: python3-numpy)")
  return()
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${python}" "${CHECK}" generate "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_transfer.py generate failed (exit ${rc}):\n${out}")
endif()
message(STATUS "${out}")

# runs symaxis transfer ARGN in WORK_DIR and requires exit CODE with output matching REGEX
function(expect code regex)
  execute_process(COMMAND "${SYMAXIS}" transfer ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${code})
    message(FATAL_ERROR "symaxis transfer ${ARGN}: exit ${rc}, expected ${code}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  if(NOT "${regex}" STREQUAL "" AND NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "symaxis transfer ${ARGN}: output does not match '${regex}'\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

# runs the check of OUTPUT (KIND DIRECTION MAP, see check_transfer.py); sets rc and out
function(run_check kind direction map output)
  execute_process(COMMAND "${python}" "${CHECK}" check "${WORK_DIR}" ${kind} ${direction} ${map} "${output}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE text ERROR_VARIABLE text)
  set(rc "${code}" PARENT_SCOPE)
  set(out "${text}" PARENT_SCOPE)
endfunction()
function(check_output kind direction map output)
  run_check(${kind} ${direction} ${map} "${WORK_DIR}/${output}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "symaxis transfer --${kind} (${direction}, ${map} map) wrote a wrong ${output}:\n${out}")
  endif()
  message(STATUS "${out}")
endfunction()

set(W "${WORK_DIR}")
# onto b through the known permutation; the default output names, in the current folder
expect(0 "labels of .*a.off carried onto .*b.off .*: 259 vertices, 3 labels.*wrote b.transferred.ply, b.transferred.txt"
       "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/labels_a.txt")
check_output(labels push perm b.transferred.ply)
expect(0 "" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --scalars "${W}/scalars_a.txt" -o out/scalars_push.ply)
check_output(scalars push perm out/scalars_push.ply)
expect(0 "" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --colors --out=out/colors_push.ply)
check_output(colors push perm out/colors_push.ply)
expect(0 "" "${W}/map_perm.txt" "${W}/a_uv.obj" "${W}/b.off" --uv --out out/uv_push.obj)
check_output(uv push perm out/uv_push.obj)
# --pull: data of b onto a; default names a.transferred.*
expect(0 "wrote a.transferred.ply, a.transferred.txt"
       "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/labels_b.txt" --pull)
check_output(labels pull perm a.transferred.ply)
expect(0 "" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --scalars "${W}/scalars_b.txt" --pull -o out/scalars_pull.ply)
check_output(scalars pull perm out/scalars_pull.ply)
# --pull through a map whose images are inside faces (the 5-column form): interpolation
expect(0 "" "${W}/map_interior.txt" "${W}/a.off" "${W}/b.off" --scalars "${W}/scalars_b.txt" --pull
       -o out/scalars_pull_interior.ply)
check_output(scalars pull interior out/scalars_pull_interior.ply)
expect(0 "" "${W}/map_interior.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/labels_b.txt" --pull
       -o out/labels_pull_interior.ply)
check_output(labels pull interior out/labels_pull_interior.ply)
expect(0 "" "${W}/map_interior.txt" "${W}/a.off" "${W}/b.off" --colors --pull -o out/colors_pull_interior.ply)
check_output(colors pull interior out/colors_pull_interior.ply)
expect(0 "" "${W}/map_interior.txt" "${W}/a.off" "${W}/b_uv.obj" --uv --pull -o out/uv_pull_interior.obj)
check_output(uv pull interior out/uv_pull_interior.obj)
# --quiet: nothing on stdout
expect(0 "" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --colors -q -o out/quiet.ply)
if(NOT last_out STREQUAL "")
  message(FATAL_ERROR "symaxis transfer -q printed:\n${last_out}")
endif()

# the proof that the check fails: a copy of b.transferred.ply with one label changed in the .txt,
# and one with a scalar moved by 1e-5 (the tolerance is 1e-6)
file(MAKE_DIRECTORY "${W}/corrupted")
file(COPY "${W}/b.transferred.ply" DESTINATION "${W}/corrupted")
file(STRINGS "${W}/b.transferred.txt" labels)
list(GET labels 0 first)
if(first STREQUAL "1")
  set(other 6)
else()
  set(other 1)
endif()
list(REMOVE_AT labels 0)
list(INSERT labels 0 ${other})
string(REPLACE ";" "\n" text "${labels}")
file(WRITE "${W}/corrupted/b.transferred.txt" "${text}\n")
run_check(labels push perm "${W}/corrupted/b.transferred.ply")
if(NOT rc EQUAL 1 OR NOT out MATCHES "b.transferred.txt: 1 of 259 vertices differ .*first vertex 0")
  message(FATAL_ERROR "the check passed a wrong label (exit ${rc}):\n${out}")
endif()
file(COPY "${W}/out/scalars_push.ply" DESTINATION "${W}/corrupted")
execute_process(COMMAND "${python}" -c "import numpy, sys; v = numpy.loadtxt(sys.argv[1]); v[7] += 1e-5; \
numpy.savetxt(sys.argv[2], v, fmt='%.17g')" "${W}/out/scalars_push.txt" "${W}/corrupted/scalars_push.txt")
run_check(scalars push perm "${W}/corrupted/scalars_push.ply")
if(NOT rc EQUAL 1 OR NOT out MATCHES "scalars_push.txt: 1 of 259 vertices differ .*first vertex 7")
  message(FATAL_ERROR "the check passed a wrong scalar (exit ${rc}):\n${out}")
endif()
message(STATUS "the check fails on corrupted outputs, as it must")

# error cases
expect(1 "give one of --colors, --labels FILE, --scalars FILE and --uv" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off")
expect(1 "give only one of" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --colors --scalars "${W}/scalars_a.txt")
expect(1 "usage: symaxis transfer MAP A B" "${W}/map_perm.txt" "${W}/a.off" --colors)
expect(1 "--out must end in .ply" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --colors -o out/x.obj)
expect(1 "--out must end in .obj" "${W}/map_perm.txt" "${W}/a_uv.obj" "${W}/b.off" --uv -o out/x.ply)
expect(2 "scalars_short.txt: line [0-9]+: 257 values, the mesh has 259 vertices"
       "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --scalars "${W}/scalars_short.txt")
expect(2 "scalars_long.txt: line [0-9]+: 260 values, the mesh has 259 vertices"
       "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --scalars "${W}/scalars_long.txt" --quiet)
expect(2 "labels_float.txt: line 3: '1.5' is not an integer label"
       "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/labels_float.txt")
expect(2 "missing.txt: cannot open" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/missing.txt")
expect(2 "seam.obj: line [0-9]+: vertex 1 has two texture coordinates .*texture seam"
       "${W}/map_perm.txt" "${W}/seam.obj" "${W}/b.off" --uv)
expect(2 "a.off: --uv reads texture coordinates from an OBJ file with vt records, not OFF"
       "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --uv)
file(STRINGS "${W}/map_perm.txt" rows LIMIT_COUNT 10)
string(REPLACE ";" "\n" text "${rows}")
file(WRITE "${W}/map_short.txt" "${text}\n")
expect(2 "map_short.txt: the map has 10 lines for 259 source vertices"
       "${W}/map_short.txt" "${W}/a.off" "${W}/b.off" --colors)
file(WRITE "${W}/blocker" "a file where the output folder should be\n")
expect(6 "cannot create the output folder" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --colors
       -o "${W}/blocker/sub/x.ply")
# --help lists every option
expect(0 "usage: symaxis transfer MAP A B" --help)
foreach(option "--colors" "--labels FILE" "--scalars FILE" "--uv" "--pull" "-o, --out FILE" "--png" "--size"
               "--view" "--up" "--threads N" "-q, --quiet" "-h, --help")
  string(REPLACE "-" "\\-" pattern "${option}")
  if(NOT last_out MATCHES "\n +${pattern} ")
    message(FATAL_ERROR "symaxis transfer --help does not list ${option}:\n${last_out}")
  endif()
endforeach()
if(NOT last_out MATCHES "B.transferred.txt")
  message(FATAL_ERROR "symaxis transfer --help does not name the .txt output:\n${last_out}")
endif()

# --png: a picture beside the result (exit 5 when there is no renderer)
find_program(f3d f3d)
find_program(xvfb xvfb-run)
if(f3d AND (xvfb OR DEFINED ENV{DISPLAY}))
  expect(0 "" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/labels_a.txt" --png --size 320x240
         -o out/picture.ply)
  if(NOT EXISTS "${W}/out/picture.png")
    message(FATAL_ERROR "symaxis transfer --png did not draw out/picture.png")
  endif()
else()
  expect(5 "" "${W}/map_perm.txt" "${W}/a.off" "${W}/b.off" --labels "${W}/labels_a.txt" --png -o out/picture.ply)
endif()
message(STATUS "symaxis transfer: every output and error case as expected")
