# Checks the package's architecture floors on a source tree and fails listing every violation:
#   cmake -DROOT=<package source root> -P check_package_structure.cmake
#
# 1. Include order: data flows one way. Every header under include/ has a layer (the table below,
#    lowest first); a package header includes only package headers of its layer or below. The
#    evaluation headers are on top: no algorithm header includes them. An include <CGAL/x> is the
#    package's when ROOT/include/CGAL/x exists; CGAL's own headers are ignored.
# 2. Sizes (one stage per header): find_surface_correspondence.h <= 300 lines, every other header
#    directly in include/CGAL/ <= 500, every file under internal/ (at any depth) <= 800.
# 3. Each named-parameter default is written once: `choose_parameter(get_parameter(` appears only
#    in a settings reader, the body of a function named from_named_parameters (under include/ and
#    examples/, also when broken after `choose_parameter(`). A body starts at a code line (not a
#    comment line) naming `from_named_parameters(` other than in a call (one after `=`, `(`, `,`,
#    `{`, `.`, `->` or `return`) and ends at the line where its braces balance; a `;` before its
#    first `{` makes it a declaration instead. Braces in comments and strings count: keep them
#    balanced there. Reads of CGAL's own parameters (`CGAL::internal_np::vertex_point`, ...),
#    whose defaults are CGAL's, are not the package's defaults and are allowed anywhere.
# 4. The examples and the CLI use the public API only: no `internal::` in any file under examples/.

cmake_minimum_required(VERSION 3.16)
if(NOT ROOT OR NOT IS_DIRECTORY "${ROOT}/include/CGAL")
  message(FATAL_ERROR "usage: cmake -DROOT=<package source root> -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
file(RELATIVE_PATH script "${CMAKE_CURRENT_LIST_DIR}/../../.." "${CMAKE_CURRENT_LIST_FILE}")

# Layer names, indexed by layer number. Layer 0 is a utility: any layer may include it, and it
# includes no other package header.
set(layer_names
  "utility" "parameters, errors, maps" "input" "work mesh and wrap" "geodesics and features"
  "conformal toolkit" "dense-map layer" "symmetry axes" "surface analysis" "alignment"
  "surface correspondence" "extrapolation and BIM" "pipeline" "evaluation")
set(evaluation_layer 13)

# The layer of every header, relative to include/CGAL/ ('*' matches within one folder level).
set(layer_table
  "0  Symmetry_axis_correspondence/run_both.h"
  "1  Symmetry_axis_correspondence/parameters.h"
  "1  Symmetry_axis_correspondence/Input_error.h"
  "1  Symmetry_axis_correspondence/Surface_map.h"
  "1  Symmetry_axis_correspondence/internal/nearest_vertex.h"
  "1  Symmetry_axis_correspondence/internal/vertex_neighbours.h"
  "2  Symmetry_axis_correspondence/read_input.h"
  "2  Symmetry_axis_correspondence/Mesh_classification.h"
  "2  Symmetry_axis_correspondence/internal/soup_repair.h"
  "2  Symmetry_axis_correspondence/internal/input_diagnosis.h"
  "3  wrap_genus_zero.h"
  "3  Symmetry_axis_correspondence/Work_mesh.h"
  "3  Symmetry_axis_correspondence/internal/genus_zero_wrap/*"
  "3  Symmetry_axis_correspondence/internal/remesh_to_vertex_count.h"
  "3  Symmetry_axis_correspondence/internal/canonical_mesh.h"
  "4  surface_geodesics.h"
  "4  Symmetry_axis_correspondence/Geodesic_distance_solver.h"
  "4  Symmetry_axis_correspondence/geodesic_features.h"
  "4  Symmetry_axis_correspondence/internal/geodesics_*.h"
  "4  Symmetry_axis_correspondence/internal/edge_graph_distances.h"
  "5  Symmetry_axis_correspondence/Mid_edge_flattening.h"
  "5  Symmetry_axis_correspondence/Mobius_transformation.h"
  "5  Symmetry_axis_correspondence/Conformal_map.h"
  "5  Symmetry_axis_correspondence/Conformal_surface.h"
  "5  Symmetry_axis_correspondence/internal/planar_kd_tree.h"
  "6  Symmetry_axis_correspondence/Blended_map.h"
  "6  Symmetry_axis_correspondence/internal/dense_map/*"
  "6  interpolate_correspondences.h"
  "6  Symmetry_axis_correspondence/Map_quality.h"
  "6  Symmetry_axis_correspondence/internal/map_quality/*"
  "6  Symmetry_axis_correspondence/Pair_plausibility.h"
  "7  extract_symmetry_axes.h"
  "7  Symmetry_axis_correspondence/Symmetry_axis.h"
  "7  Symmetry_axis_correspondence/internal/reflection_planes.h"
  "7  Symmetry_axis_correspondence/internal/axis_extraction.h"
  "7  Symmetry_axis_correspondence/internal/antisymmetric_field.h"
  "7  Symmetry_axis_correspondence/internal/intrinsic_symmetry.h"
  "8  Symmetry_axis_correspondence/Surface_analysis.h"
  "8  Symmetry_axis_correspondence/Surface_analysis_io.h"
  "8  Symmetry_axis_correspondence/internal/analysis_io.h"
  "8  Symmetry_axis_correspondence/internal/analysis_parameters.h"
  "9  align_symmetry_axes.h"
  "9  Symmetry_axis_correspondence/Axis_alignment.h"
  "7  Symmetry_axis_correspondence/Axis_descriptors.h"
  "9  Symmetry_axis_correspondence/internal/cyclic_dtw.h"
  "7  Symmetry_axis_correspondence/internal/axis_descriptors.h"
  "9  Symmetry_axis_correspondence/internal/axis_alignment_search.h"
  "9  Symmetry_axis_correspondence/internal/landmark_alignment.h"
  "10 Symmetry_axis_correspondence/Surface_correspondence.h"
  "11 extrapolate_correspondences.h"
  "11 blended_intrinsic_map.h"
  "11 Symmetry_axis_correspondence/internal/axis_features.h"
  "11 Symmetry_axis_correspondence/internal/extrapolation.h"
  "12 find_surface_correspondence.h"
  "13 Symmetry_axis_correspondence/Ground_truth.h"
  "13 Symmetry_axis_correspondence/evaluate_correspondence.h"
)

# Lines of a file as a list: ';', '[', ']' and '\' are masked so that list splitting keeps lines
# whole (none of the patterns below contains them).
function(read_lines file out)
  file(READ "${file}" text)
  string(REPLACE "\\" "<bs>" text "${text}")
  string(REPLACE ";" "<sc>" text "${text}")
  string(REPLACE "[" "<lb>" text "${text}")
  string(REPLACE "]" "<rb>" text "${text}")
  string(REPLACE "\r" "" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Number of lines of a file, as `wc -l` counts them (plus an unterminated last line).
function(count_lines file out)
  file(READ "${file}" text)
  string(REGEX REPLACE "[^\n]" "" newlines "${text}")
  string(LENGTH "${newlines}" n)
  if(NOT text STREQUAL "" AND NOT text MATCHES "\n$")
    math(EXPR n "${n} + 1")
  endif()
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# Layer of a header given relative to include/CGAL/, or "" when the table has none.
set(layer_regexes "")
set(layer_numbers "")
foreach(entry IN LISTS layer_table)
  string(REGEX MATCH "^([0-9]+) +(.+)$" _ "${entry}")
  string(REPLACE "." "\\." regex "${CMAKE_MATCH_2}")
  string(REPLACE "*" "[^/]*" regex "${regex}")
  list(APPEND layer_regexes "^${regex}$")
  list(APPEND layer_numbers ${CMAKE_MATCH_1})
endforeach()
function(layer_of header out)
  set(${out} "" PARENT_SCOPE)
  set(i 0)
  foreach(regex IN LISTS layer_regexes)
    if(header MATCHES "${regex}")
      list(GET layer_numbers ${i} layer)
      set(${out} ${layer} PARENT_SCOPE)
      return()
    endif()
    math(EXPR i "${i} + 1")
  endforeach()
endfunction()
function(describe_layer layer out)
  list(GET layer_names ${layer} name)
  set(${out} "layer ${layer} (${name})" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE headers RELATIVE "${ROOT}/include/CGAL" "${ROOT}/include/CGAL/*.h" "${ROOT}/include/CGAL/*.hpp")
list(SORT headers)
file(GLOB_RECURSE example_files RELATIVE "${ROOT}" "${ROOT}/examples/*")
list(SORT example_files)

# 1. Include order.
set(order_failures "")
foreach(header IN LISTS headers)
  layer_of("${header}" layer)
  if(layer STREQUAL "")
    list(APPEND order_failures
      "include/CGAL/${header}: has no layer: add it to the layer table in ${script}")
    continue()
  endif()
  describe_layer(${layer} own)
  read_lines("${ROOT}/include/CGAL/${header}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]CGAL/([^>\"]+)[>\"]")
      continue()
    endif()
    set(included "${CMAKE_MATCH_1}")
    if(NOT EXISTS "${ROOT}/include/CGAL/${included}")
      continue() # one of CGAL's own headers
    endif()
    layer_of("${included}" included_layer)
    if(included_layer STREQUAL "" OR NOT included_layer GREATER layer)
      continue() # unassigned headers are reported on their own
    endif()
    describe_layer(${included_layer} theirs)
    if(included_layer EQUAL evaluation_layer)
      set(rule "no algorithm header includes an evaluation header")
    else()
      set(rule "a header includes only headers of its layer or below")
    endif()
    list(APPEND order_failures
      "include/CGAL/${header}:${number}: ${own} includes CGAL/${included} of ${theirs}: ${rule}")
  endforeach()
endforeach()

# 2. Sizes.
set(size_failures "")
file(GLOB_RECURSE internal_files RELATIVE "${ROOT}/include/CGAL"
  "${ROOT}/include/CGAL/Symmetry_axis_correspondence/internal/*")
set(sized_files ${headers} ${internal_files})
list(REMOVE_DUPLICATES sized_files)
foreach(file IN LISTS sized_files)
  if(file STREQUAL "find_surface_correspondence.h")
    set(limit 300)
    set(rule "the pipeline header holds the pipeline and the choice between the two maps only")
  elseif(NOT file MATCHES "/")
    set(limit 500)
    set(rule "no header directly in include/CGAL/ above 500 lines")
  elseif(file IN_LIST internal_files)
    set(limit 800)
    set(rule "no file under internal/ above 800 lines")
  else()
    continue()
  endif()
  count_lines("${ROOT}/include/CGAL/${file}" n)
  if(n GREATER limit)
    list(APPEND size_failures "include/CGAL/${file}: ${n} lines, above ${limit}: ${rule}")
  endif()
endforeach()

# 3. Named-parameter defaults read in settings readers only.
set(reader_failures "")
set(scanned "")
foreach(header IN LISTS headers)
  list(APPEND scanned "include/CGAL/${header}")
endforeach()
list(APPEND scanned ${example_files})
set(reader_rule "each default is read once, in its settings struct's from_named_parameters()")
set(call_regex "(=|\\(|,|{|\\.|->|return)[ \t]*([A-Za-z0-9_]+::)*from_named_parameters[ \t]*\\(")
# choose_parameter(get_parameter( with optional qualification, maybe broken after the first '('.
set(choose_regex "choose_parameter[ \t]*\\(")
set(get_regex "^[ \t]*([A-Za-z0-9_]+::)*get_parameter(_reference)?[ \t]*\\(")
foreach(file IN LISTS scanned)
  file(READ "${ROOT}/${file}" text)
  if(NOT text MATCHES "choose_parameter[ \t\n]*\\([ \t\n]*([A-Za-z0-9_]+::)*get_parameter")
    continue()
  endif()
  read_lines("${ROOT}/${file}" lines)
  set(number 0)
  set(in_reader OFF)
  set(open_choose "") # number of the line that ends with choose_parameter( outside a reader
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(NOT in_reader AND line MATCHES "from_named_parameters[ \t]*\\("
       AND NOT line MATCHES "${call_regex}" AND NOT line MATCHES "^[ \t]*(//|/\\*|\\*)")
      set(in_reader ON)
      set(depth 0)
      set(opened OFF)
    endif()
    if(in_reader)
      string(FIND "${line}" "{" first_open)
      string(FIND "${line}" "<sc>" first_semicolon)
      if(NOT opened AND first_semicolon GREATER -1 AND (first_open EQUAL -1 OR first_semicolon LESS first_open))
        set(in_reader OFF) # a declaration, or a call the rule above did not recognise
      else()
        string(REGEX REPLACE "[^{]" "" opens "${line}")
        string(REGEX REPLACE "[^}]" "" closes "${line}")
        string(LENGTH "${opens}" n_open)
        string(LENGTH "${closes}" n_close)
        math(EXPR depth "${depth} + ${n_open} - ${n_close}")
        if(n_open GREATER 0)
          set(opened ON)
        endif()
        if(opened AND depth LESS_EQUAL 0)
          set(in_reader OFF) # the body ends on this line, which is still inside it
        endif()
        set(open_choose "")
        continue()
      endif()
    endif()
    set(at "")
    if(open_choose AND line MATCHES "${get_regex}")
      set(at ${open_choose})
    else()
      string(REGEX MATCH "${choose_regex}(.*)$" _ "${line}")
      set(rest "${CMAKE_MATCH_1}")
      if(rest MATCHES "${get_regex}")
        set(at ${number})
      endif()
    endif()
    set(open_choose "")
    if(line MATCHES "${choose_regex}[ \t]*$")
      set(open_choose ${number})
    endif()
    if(at)
      set(what "a named parameter")
      if(line MATCHES "get_parameter(_reference)?[ \t]*\\([^,]*,[ \t]*([A-Za-z0-9_:]+)")
        set(what "${CMAKE_MATCH_2}")
      endif()
      # CGAL's own named parameters (vertex_point, ...) carry CGAL's defaults, not the package's
      if(what MATCHES "^CGAL::internal_np::")
        continue()
      endif()
      list(APPEND reader_failures "${file}:${at}: reads ${what} outside a settings reader: ${reader_rule}")
    endif()
  endforeach()
endforeach()

# 4. No internal:: under examples/.
set(example_failures "")
foreach(file IN LISTS example_files)
  file(READ "${ROOT}/${file}" text)
  if(NOT text MATCHES "internal::")
    continue()
  endif()
  read_lines("${ROOT}/${file}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(line MATCHES "([A-Za-z0-9_]+::)*internal::[A-Za-z0-9_]*")
      list(APPEND example_failures
        "${file}:${number}: uses ${CMAKE_MATCH_0}: the examples and the CLI use the public API only")
    endif()
  endforeach()
endforeach()

# Report every failure of every check, then fail.
set(total 0)
set(summary "")
foreach(check "order;include order" "size;sizes" "reader;defaults read outside settings readers"
              "example;internal:: under examples/")
  list(GET check 0 key)
  list(GET check 1 title)
  list(LENGTH ${key}_failures n)
  if(n GREATER 0)
    message("${title}: ${n} violation(s)")
    foreach(failure IN LISTS ${key}_failures)
      message("  ${failure}")
    endforeach()
    math(EXPR total "${total} + ${n}")
    list(APPEND summary "${title} ${n}")
  endif()
endforeach()
if(total GREATER 0)
  string(REPLACE ";" ", " summary "${summary}")
  message(FATAL_ERROR "package structure: ${total} violation(s) (${summary}), listed above")
endif()
message(STATUS "package structure: include order, sizes, settings readers and examples all conform")
