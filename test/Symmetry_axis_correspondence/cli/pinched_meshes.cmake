# A closed surface pinched at a point, for the CLI tests: two octahedra, one stretched along x
# and one along y, sharing the vertex (0 0 0). The reader splits that non-manifold vertex into
# two mesh vertices; the work meshes are genus-zero wraps.
#   write_pinched_meshes(COARSE FINE): COARSE the 11-vertex surface, FINE the same surface
#   subdivided twice (each triangle into four, 131 vertices), so that several of its vertices
#   lie near the pinch, on both sides.
# Integer coordinates throughout (CMake has integer arithmetic only): a subdivision doubles the
# coordinates, so that each edge midpoint is the sum of the edge's ends.

# OUT = the vertex at the midpoint of edge (P, Q), made on first use (in pinched_subdivide)
macro(midpoint p q out)
  if(${p} LESS ${q})
    set(key "${p}_${q}")
  else()
    set(key "${q}_${p}")
  endif()
  if(NOT DEFINED mid_${key})
    foreach(axis X Y Z)
      list(GET ${axis} ${p} cp)
      list(GET ${axis} ${q} cq)
      math(EXPR s "${cp} + ${cq}")
      list(APPEND new_${axis} ${s})
    endforeach()
    set(mid_${key} ${n})
    math(EXPR n "${n} + 1")
  endif()
  set(${out} ${mid_${key}})
endmacro()

# one 1-to-4 subdivision of the mesh in X, Y, Z (coordinates) and F (3 corner ids a face),
# in the caller's variables
function(pinched_subdivide)
  foreach(axis X Y Z)
    set(new_${axis})
    foreach(v IN LISTS ${axis})
      math(EXPR w "2 * ${v}")
      list(APPEND new_${axis} ${w})
    endforeach()
  endforeach()
  list(LENGTH X n)
  set(new_F)
  list(LENGTH F n3)
  math(EXPR last "${n3} / 3 - 1")
  foreach(f RANGE ${last})
    math(EXPR i "3 * ${f}")
    list(GET F ${i} a)
    math(EXPR i "${i} + 1")
    list(GET F ${i} b)
    math(EXPR i "${i} + 1")
    list(GET F ${i} c)
    midpoint(${a} ${b} ab)
    midpoint(${b} ${c} bc)
    midpoint(${c} ${a} ca)
    # the three corner triangles, then the middle one, each in the face's orientation
    list(APPEND new_F ${a} ${ab} ${ca} ${ab} ${b} ${bc} ${ca} ${bc} ${c} ${ab} ${bc} ${ca})
  endforeach()
  foreach(name X Y Z F)
    set(${name} ${new_${name}} PARENT_SCOPE)
  endforeach()
endfunction()

# writes the mesh in X, Y, Z, F to FILE as OFF
function(pinched_write file)
  list(LENGTH X nv)
  list(LENGTH F n3)
  math(EXPR nf "${n3} / 3")
  set(text "OFF\n${nv} ${nf} 0\n")
  math(EXPR last "${nv} - 1")
  foreach(i RANGE ${last})
    list(GET X ${i} x)
    list(GET Y ${i} y)
    list(GET Z ${i} z)
    string(APPEND text "${x} ${y} ${z}\n")
  endforeach()
  math(EXPR last "${nf} - 1")
  foreach(f RANGE ${last})
    math(EXPR i "3 * ${f}")
    list(SUBLIST F ${i} 3 corners)
    string(REPLACE ";" " " corners "${corners}")
    string(APPEND text "3 ${corners}\n")
  endforeach()
  file(WRITE "${file}" "${text}")
endfunction()

function(write_pinched_meshes coarse fine)
  # vertex 0 is the pinch; 1-5 the other corners of the upper octahedron (+x, -x, +y, -y, top),
  # 6-10 those of the lower one (+x, -x, +y, -y, bottom); faces outward
  set(X 0 3 -3 0 0 0 1 -1 0 0 0)
  set(Y 0 0 0 1 -1 0 0 0 3 -3 0)
  set(Z 0 1 1 1 1 2 -1 -1 -1 -1 -3)
  set(F 1 3 5  3 2 5  2 4 5  4 1 5  3 1 0  2 3 0  4 2 0  1 4 0
        6 8 0  8 7 0  7 9 0  9 6 0  8 6 10  7 8 10  9 7 10  6 9 10)
  pinched_write("${coarse}")
  pinched_subdivide()
  pinched_subdivide()
  pinched_write("${fine}")
endfunction()
