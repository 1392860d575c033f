# Proves that check_package_structure.cmake can fail: it must pass on a small conforming fake
# tree, and fail on a copy with one violation of each kind, reporting each (file, line) and no other.
#   cmake -DCHECK=<check_package_structure.cmake> -DWORK_DIR=<scratch folder> -P check_detects_violations.cmake

cmake_minimum_required(VERSION 3.16)
if(NOT CHECK OR NOT WORK_DIR)
  message(FATAL_ERROR "usage: cmake -DCHECK=<script> -DWORK_DIR=<folder> -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
set(sac "include/CGAL/Symmetry_axis_correspondence")

function(write_lines file count)
  string(REPEAT "// filler\n" ${count} text)
  file(WRITE "${file}" "${text}")
endfunction()

# A conforming tree: downward and same-layer includes, a CGAL header absent from the tree, files
# at their size limits, defaults read in readers (nested block, broken line, out-of-class
# definition), from_named_parameters( in a comment and in a declaration.
function(write_clean_tree root)
  file(REMOVE_RECURSE "${root}")
  file(WRITE "${root}/${sac}/parameters.h" [==[
#include <CGAL/boost/graph/named_function_params.h>
#include <CGAL/Symmetry_axis_correspondence/run_both.h>
]==])
  file(WRITE "${root}/${sac}/run_both.h" "// a utility\n")
  file(WRITE "${root}/${sac}/Work_mesh.h" [==[
#include <CGAL/Symmetry_axis_correspondence/parameters.h>
#include <CGAL/wrap_genus_zero.h>
struct Work_mesh_settings {
  std::size_t n = 10; ///< {balanced} braces in a comment
  /// read by from_named_parameters() (a comment line, not a reader)
  template <class NP>
  static Work_mesh_settings from_named_parameters(const NP& np)
  {
    Work_mesh_settings s;
    if (true) {
      s.n = choose_parameter(get_parameter(np, internal_np::a), s.n);
    }
    s.n = choose_parameter(
      get_parameter(np, internal_np::b), s.n);
    return s;
  }
  template <class NP> static Work_mesh_settings from_named_parameters(const NP& np, int);
};
template <class NP> Work_mesh_settings Work_mesh_settings::from_named_parameters(const NP& np, int) { return {choose_parameter(get_parameter(np, internal_np::c), 1)}; }
]==])
  write_lines("${root}/include/CGAL/wrap_genus_zero.h" 500)
  write_lines("${root}/include/CGAL/find_surface_correspondence.h" 300)
  write_lines("${root}/${sac}/internal/genus_zero_wrap/bvh.h" 800)
  file(WRITE "${root}/${sac}/Ground_truth.h" "// evaluation\n")
  file(WRITE "${root}/${sac}/evaluate_correspondence.h"
    "#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>\n")
  file(WRITE "${root}/examples/Symmetry_axis_correspondence/cli.cpp"
    "int main() { return CGAL::parameters::number_of_work_vertices(10) ? 0 : 1; } // internal_np\n")
endfunction()

function(run_check root out_rc out_text)
  execute_process(COMMAND "${CMAKE_COMMAND}" -DROOT=${root} -P "${CHECK}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE text)
  set(${out_rc} "${rc}" PARENT_SCOPE)
  set(${out_text} "${text}" PARENT_SCOPE)
endfunction()

set(failures "")

set(clean "${WORK_DIR}/clean")
write_clean_tree("${clean}")
run_check("${clean}" rc text)
if(NOT rc EQUAL 0)
  list(APPEND failures "the check fails on the conforming tree:\n${text}")
endif()

# One violation of each kind (and of each rule within a kind).
set(bad "${WORK_DIR}/violations")
write_clean_tree("${bad}")
file(APPEND "${bad}/${sac}/parameters.h" "#include <CGAL/find_surface_correspondence.h>\n")
file(WRITE "${bad}/${sac}/internal/intrinsic_symmetry.h"
  "#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>\n")
file(WRITE "${bad}/${sac}/internal/unlisted.h" "// no layer\n")
write_lines("${bad}/include/CGAL/find_surface_correspondence.h" 301)
write_lines("${bad}/include/CGAL/wrap_genus_zero.h" 501)
write_lines("${bad}/${sac}/internal/genus_zero_wrap/bvh.h" 801)
file(APPEND "${bad}/${sac}/Work_mesh.h" [==[
template <class NP> void f(const NP& np) {
  const auto s = Work_mesh_settings::from_named_parameters(np);
  const int x = choose_parameter(get_parameter(np, internal_np::d), 1);
  if (Work_mesh_settings::from_named_parameters(np).n > 0) {
    const int y = choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::e), 2);
  }
}
]==])
file(WRITE "${bad}/examples/Symmetry_axis_correspondence/symaxis/command.h"
  "// the command\nauto v = SAC::internal::nearest_corner(m, p);\n")
run_check("${bad}" rc text)
if(rc EQUAL 0)
  list(APPEND failures "the check passes on the tree with violations:\n${text}")
endif()
foreach(expected
    "include order: 3 violation(s)"
    "${sac}/parameters.h:3: layer 1 (parameters, errors, maps) includes CGAL/find_surface_correspondence.h of layer 12 (pipeline): a header includes only headers of its layer or below"
    "${sac}/internal/intrinsic_symmetry.h:1: layer 7 (symmetry axes) includes CGAL/Symmetry_axis_correspondence/Ground_truth.h of layer 13 (evaluation): no algorithm header includes an evaluation header"
    "${sac}/internal/unlisted.h: has no layer: add it to the layer table in test/Symmetry_axis_correspondence/structure/check_package_structure.cmake"
    "sizes: 3 violation(s)"
    "include/CGAL/find_surface_correspondence.h: 301 lines, above 300"
    "include/CGAL/wrap_genus_zero.h: 501 lines, above 500"
    "${sac}/internal/genus_zero_wrap/bvh.h: 801 lines, above 800"
    "defaults read outside settings readers: 2 violation(s)"
    "${sac}/Work_mesh.h:22: reads internal_np::d outside a settings reader"
    "${sac}/Work_mesh.h:24: reads internal_np::e outside a settings reader"
    "internal:: under examples/: 1 violation(s)"
    "examples/Symmetry_axis_correspondence/symaxis/command.h:2: uses SAC::internal::nearest_corner: the examples and the CLI use the public API only")
  string(FIND "${text}" "${expected}" at)
  if(at EQUAL -1)
    list(APPEND failures "missing from the report: ${expected}")
  endif()
endforeach()

if(failures)
  foreach(failure IN LISTS failures)
    message("${failure}")
  endforeach()
  message("--- the report on the tree with violations:\n${text}")
  list(LENGTH failures n)
  message(FATAL_ERROR "the structure check fails ${n} of its own cases, listed above")
endif()
message(STATUS "the structure check passes on a conforming tree and reports each violation")
