// A table of bad (and good but nasty) mesh files, shared by the reader tests (test_input.cpp),
// the fuzzers' seed corpora and the robustness benchmark (write_bad_inputs DIR writes them all).
// Each entry: a file name whose extension selects the reader, its bytes, the Input_problem that
// read_input() must report (none: the file must read fine) and a fragment of the message.
// No CGAL include: write_bad_inputs builds in seconds.
#ifndef SYMAXIS_TEST_BAD_INPUTS_H
#define SYMAXIS_TEST_BAD_INPUTS_H

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace symaxis_bad_inputs {

using Problem = CGAL::Symmetry_axis_correspondence::Input_problem;

struct Bad_input
{
  std::string name;               ///< file name; the extension selects the reader
  std::string bytes;              ///< the file's content
  std::optional<Problem> problem; ///< what read_input() reports; none: the file reads fine
  std::string message;            ///< a fragment of the error message (empty when none)
};

namespace detail {

// little-endian encodings of binary fields
template <class T>
std::string le(T v)
{
  std::string s(sizeof(T), '\0');
  std::memcpy(&s[0], &v, sizeof(T)); // x86 and ARM are little-endian
  return s;
}

struct Soup
{
  std::vector<std::vector<double>> points;
  std::vector<std::vector<long long>> faces;
};

// the regular octahedron, outward
inline Soup octahedron()
{
  return {{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
          {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};
}

inline std::string num(double x)
{
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x); // nan, inf, -inf as C writes them
  return b;
}

inline std::string coords(const std::vector<double>& p)
{
  return num(p[0]) + " " + num(p[1]) + " " + num(p[2]);
}

// the vertex lines "x y z" and face lines "n i_1 ... i_n" of OFF and ASCII PLY
inline std::string point_and_face_lines(const Soup& s)
{
  std::string t;
  for (const auto& p : s.points)
    t += coords(p) + "\n";
  for (const auto& f : s.faces) {
    t += std::to_string(f.size());
    for (long long i : f)
      t += " " + std::to_string(i);
    t += "\n";
  }
  return t;
}

inline std::string off(const Soup& s, const std::string& counts = "")
{
  return "OFF\n" + (counts.empty() ? std::to_string(s.points.size()) + " " + std::to_string(s.faces.size()) + " 0"
                                   : counts) +
         "\n" + point_and_face_lines(s);
}

inline std::string obj(const Soup& s)
{
  std::string t;
  for (const auto& p : s.points)
    t += "v " + coords(p) + "\n";
  for (const auto& f : s.faces) {
    t += "f";
    for (long long i : f)
      t += " " + std::to_string(i + 1);
    t += "\n";
  }
  return t;
}

inline std::string ply_header(const std::string& format, const std::string& nv, const std::string& nf,
                              const std::string& vertex_props = "property float x\nproperty float y\nproperty float z\n",
                              const std::string& face_props = "property list uchar int vertex_indices\n")
{
  return "ply\nformat " + format + " 1.0\nelement vertex " + nv + "\n" + vertex_props +
         "element face " + nf + "\n" + face_props + "end_header\n";
}

inline std::string ascii_ply(const Soup& s, const std::string& nv = "", const std::string& nf = "",
                             bool doubles = false)
{
  std::string t = ply_header("ascii", nv.empty() ? std::to_string(s.points.size()) : nv,
                             nf.empty() ? std::to_string(s.faces.size()) : nf,
                             doubles ? "property double x\nproperty double y\nproperty double z\n"
                                     : "property float x\nproperty float y\nproperty float z\n");
  return t + point_and_face_lines(s);
}

// binary little-endian PLY: float (or double) x y z, faces as uchar count + int indices
inline std::string binary_ply(const Soup& s, const std::string& nv = "", const std::string& nf = "",
                              bool doubles = false)
{
  std::string t = ply_header("binary_little_endian", nv.empty() ? std::to_string(s.points.size()) : nv,
                             nf.empty() ? std::to_string(s.faces.size()) : nf,
                             doubles ? "property double x\nproperty double y\nproperty double z\n"
                                     : "property float x\nproperty float y\nproperty float z\n");
  for (const auto& p : s.points)
    for (double x : p)
      t += doubles ? le(x) : le(float(x));
  for (const auto& f : s.faces) {
    t += le(std::uint8_t(f.size()));
    for (long long i : f)
      t += le(std::int32_t(i));
  }
  return t;
}

inline std::string ascii_stl(const Soup& s, const std::string& eol = "\n")
{
  std::string t = "solid mesh" + eol;
  for (const auto& f : s.faces) {
    t += "facet normal 0 0 0" + eol + " outer loop" + eol;
    for (long long i : f)
      t += "  vertex " + coords(s.points[std::size_t(i)]) + eol;
    t += " endloop" + eol + "endfacet" + eol;
  }
  return t + "endsolid mesh" + eol;
}

// binary STL: 80-byte header, triangle count, per triangle a normal, 3 corners, 2 bytes
inline std::string binary_stl(const Soup& s, std::uint32_t count, const std::string& header = "")
{
  std::string t = header;
  t.resize(80, ' ');
  t += le(count);
  for (const auto& f : s.faces) {
    for (int k = 0; k < 3; ++k)
      t += le(float(0));
    for (long long i : f)
      for (double x : s.points[std::size_t(i)])
        t += le(float(x));
    t += std::string(2, '\0');
  }
  return t;
}

inline std::string binary_stl(const Soup& s) { return binary_stl(s, std::uint32_t(s.faces.size())); }

// the octahedron with one coordinate replaced
inline Soup octahedron_with(std::size_t vertex, int axis, double value)
{
  Soup s = octahedron();
  s.points[vertex][std::size_t(axis)] = value;
  return s;
}

inline Soup octahedron_with_face(std::size_t face, std::vector<long long> ids)
{
  Soup s = octahedron();
  s.faces[face] = std::move(ids);
  return s;
}

// a triangle too small for its area to be representable: not collinear (exact predicate), yet
// of zero area in double precision (so none in the formats of float coordinates)
inline Soup tiny_triangle()
{
  return {{{0, 0, 0}, {1e-200, 0, 0}, {0, 1e-200, 0}}, {{0, 1, 2}}};
}

// a triangle of collinear corners: dropped as degenerate, which leaves no face
inline Soup flat_triangle()
{
  return {{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {{0, 1, 2}}};
}

// a cube of 12 triangles
inline Soup cube()
{
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
          {{0, 3, 2}, {0, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
           {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}}};
}

inline std::string crlf(const std::string& s)
{
  std::string t;
  for (char c : s) {
    if (c == '\n')
      t += '\r';
    t += c;
  }
  return t;
}

inline std::string cut(const std::string& s, std::size_t drop) { return s.substr(0, s.size() - drop); }

} // namespace detail

/// The table. Names are unique; the benchmark expects `symaxis` to exit with 2 on every entry
/// with a problem.
inline const std::vector<Bad_input>& bad_inputs()
{
  using namespace detail;
  using P = Problem;
  static const std::vector<Bad_input> table = [] {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const Soup o = octahedron();
    const std::string huge = "100000000000"; // 10^11
    std::vector<Bad_input> t;
    auto bad = [&](std::string name, std::string bytes, P p, std::string message) {
      t.push_back({std::move(name), std::move(bytes), p, std::move(message)});
    };
    auto good = [&](std::string name, std::string bytes) {
      t.push_back({std::move(name), std::move(bytes), std::nullopt, ""});
    };

    // OFF
    bad("empty.off", "", P::unreadable_file, "the file is empty");
    bad("truncated.off", cut(off(o), 24), P::unreadable_file, "truncated file: 8 faces announced");
    bad("truncated_header.off", "OFF\n", P::unreadable_file, "truncated OFF header");
    bad("garbage.off", "this is not a mesh\n", P::unreadable_file, "no OFF header");
    bad("binary_garbage.off", std::string("\x7f\x45\x4c\x46\x02\x01\x01\0\0\0", 10), P::unreadable_file, "no OFF header");
    bad("nan.off", off(octahedron_with(2, 0, nan)), P::invalid_coordinate, "line 5: vertex 2 has a non-finite");
    bad("inf.off", off(octahedron_with(3, 1, inf)), P::invalid_coordinate, "vertex 3 has a non-finite");
    bad("minus_inf.off", off(octahedron_with(0, 2, -inf)), P::invalid_coordinate, "vertex 0 has a non-finite");
    bad("overflowing_coordinate.off", cut(off(o), 0).replace(4 + 6, 1, "1e999"), P::invalid_coordinate, "non-finite");
    bad("index_out_of_range.off", off(octahedron_with_face(3, {3, 0, 6})), P::index_out_of_range, "face 3 refers to vertex 6");
    bad("negative_index.off", off(octahedron_with_face(1, {2, -1, 4})), P::index_out_of_range, "face 1 refers to vertex -1");
    bad("two_vertex_face.off", off(octahedron_with_face(0, {0, 2})), P::invalid_face, "face 0 has 2 vertices");
    bad("zero_area.off", off(tiny_triangle()), P::zero_area, "area is zero");
    bad("collinear.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", P::no_faces, "degenerate");
    bad("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", P::no_faces, "no faces");
    bad("huge_vertex_count.off", off(o, huge + " 8 0"), P::unreadable_file, "announces 100000000000 vertices");
    bad("huge_face_count.off", off(o, "6 " + huge + " 0"), P::unreadable_file, "100000000000 faces");
    bad("huge_polygon.off", cut(off(o), 8) + "4000000000 0 1 2\n", P::unreadable_file, "");
    bad("two_billion_vertices.off", off(o, "2000000000 8 0"), P::unreadable_file, "announces 2000000000 vertices");
    bad("negative_count.off", off(o, "-6 8 0"), P::unreadable_file, "invalid vertex/face counts");
    bad("huge_edge_count.off", off(o, "6 8 1868981760"), P::unreadable_file, "announces 1868981760 edges");
    bad("keyword_glued_to_counts.off", "OFF\xff" + off(o, "6 100000000 0").substr(4), P::unreadable_file,
        "announces 6 vertices and 100000000 faces");
    bad("huge_polygon_binary.off", [] {
      auto be = [](std::int32_t v) {
        std::string b = le(v);
        return std::string(b.rbegin(), b.rend());
      };
      std::string s = "OFF BINARY\n" + be(3) + be(1) + be(0);
      for (int k = 0; k < 9; ++k)
        s += be(k == 3 || k == 7 ? 0x3f800000 : 0); // floats 1.0 as big-endian bits
      return s + be(0x7fffffff) + be(0) + be(1) + be(2);
    }(), P::unreadable_file, "a face has more than 65536 vertices");
    // OFF variants: C (colours), N (normals), 4 (homogeneous) add numbers to each vertex line
    const auto variant = [&](const std::string& head, const std::string& extra, std::size_t vertex,
                             const std::string& other) {
      std::string s = head + "\n6 8 0\n";
      for (std::size_t i = 0; i < 6; ++i)
        s += coords(o.points[i]) + " " + (i == vertex ? other : extra) + "\n";
      return s + off(o).substr(off(o).find("\n3 ") + 1);
    };
    bad("two_colour_numbers.off", variant("COFF", "255 0 0 255", 2, "0.5 0.5"), P::unreadable_file,
        "vertex 2: malformed colour");
    bad("colour_out_of_range.off", variant("COFF", "255 0 0 255", 4, "300 0 0"), P::unreadable_file,
        "vertex 4: malformed colour");
    bad("colour_then_none.off", variant("COFF", "", 0, "1 0 0"), P::unreadable_file, "vertex 1: malformed colour");
    bad("missing_normal.off", variant("NOFF", "1 0 0", 3, ""), P::unreadable_file,
        "vertex 3: 3 numbers where the header's OFF variant needs 6");
    bad("homogeneous_zero.off", variant("4OFF", "1", 5, "0"), P::invalid_coordinate,
        "vertex 5 has the homogeneous coordinate 0");
    bad("coloured_truncated.off", variant("COFF", "255 0 0", 9, "").substr(0, 24) + "#" + std::string(40, '-') + "\n",
        P::unreadable_file,
        "vertex 1: 0 numbers where the header's OFF variant needs 3");
    bad("coloured_binary.off", "COFF BINARY\n" + std::string(12, '\0'), P::unreadable_file,
        "binary OFF with colours is not supported");
    bad("vertex_count_mismatch.off", off(o, "7 8 0"), P::unreadable_file, "truncated file: 8 faces announced, 7 found");
    bad("non_utf8.off", off(o).replace(14, 1, "\xff\xfe"), P::unreadable_file, "cannot parse coordinate");

    // OBJ
    bad("empty.obj", "", P::unreadable_file, "the file is empty");
    bad("truncated.obj", cut(obj(o), obj(o).size() - 30), P::unreadable_file, "fewer than 3 coordinates");
    bad("garbage.obj", "this is not a mesh\n", P::unreadable_file, "CGAL cannot parse the file as OBJ");
    bad("nan.obj", obj(octahedron_with(4, 1, nan)), P::invalid_coordinate, "vertex 4 has a non-finite");
    bad("inf.obj", obj(octahedron_with(1, 1, inf)), P::invalid_coordinate, "line 2: vertex 1 has a non-finite");
    bad("index_out_of_range.obj", obj(octahedron_with_face(4, {2, 0, 8})), P::index_out_of_range, "line 11: face 4 refers to vertex 8");
    bad("zero_index.obj", obj(octahedron_with_face(0, {-1, 2, 4})), P::index_out_of_range, "");
    bad("negative_index.obj", cut(obj(o), 0) + "f -1 -2 -9\n", P::index_out_of_range, "refers to vertex -3");
    bad("two_vertex_face.obj", obj(octahedron_with_face(7, {0, 3})), P::invalid_face, "face 7 has 2 vertices");
    bad("zero_area.obj", obj(tiny_triangle()), P::zero_area, "area is zero");
    bad("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", P::unreadable_file, "");
    bad("non_utf8.obj", "v 0 0 0\nv 1 0 0\nv 0 \xc3\x28 0\nf 1 2 3\n", P::unreadable_file, "cannot parse coordinate");

    // ASCII PLY
    bad("empty.ply", "", P::unreadable_file, "the file is empty");
    bad("truncated_ascii.ply", cut(ascii_ply(o), 30), P::unreadable_file, "");
    bad("truncated_header_ascii.ply", ascii_ply(o).substr(0, 40), P::unreadable_file, "");
    bad("garbage.ply", "this is not a mesh\n", P::unreadable_file, "CGAL cannot parse the file as PLY");
    bad("nan_ascii.ply", ascii_ply(octahedron_with(5, 2, nan)), P::invalid_coordinate, "vertex 5 has a non-finite");
    bad("inf_ascii.ply", ascii_ply(octahedron_with(0, 0, -inf)), P::invalid_coordinate, "vertex 0 has a non-finite");
    bad("index_out_of_range_ascii.ply", ascii_ply(octahedron_with_face(2, {1, 3, 9})), P::index_out_of_range, "face 2 refers to vertex 9");
    bad("negative_index_ascii.ply", ascii_ply(octahedron_with_face(2, {1, -3, 4})), P::index_out_of_range, "");
    bad("two_vertex_face_ascii.ply", ascii_ply(octahedron_with_face(6, {3, 1})), P::invalid_face, "face 6 has 2 vertices");
    bad("zero_area_ascii.ply", ascii_ply(tiny_triangle(), "", "", true), P::zero_area, "area is zero");
    bad("huge_vertex_count_ascii.ply", ascii_ply(o, huge), P::unreadable_file, "announces 100000000000 vertex");
    bad("vertex_count_mismatch_ascii.ply", ascii_ply(o, "7"), P::unreadable_file, "");
    bad("non_utf8_ascii.ply", ascii_ply(o).replace(ascii_ply(o).find("end_header") + 11, 1, "\xe9"), P::unreadable_file, "");

    bad("property_before_element.ply", "ply\nformat ascii 1.0\nproperty float x\n" + ascii_ply(o).substr(21),
        P::unreadable_file, "line 3: property x before any element");
    bad("integer_coordinates.ply",
        ply_header("ascii", "3", "1", "property int x\nproperty int y\nproperty int z\n") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        P::unreadable_file, "vertex coordinate x is of type int");
    bad("unknown_property_type.ply",
        ply_header("ascii", "3", "1", "property float x\nproperty float y\nproperty float z\nproperty float128 w\n") +
          "0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
        P::unreadable_file, "property w has an unknown type");
    bad("no_end_header.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\n",
        P::unreadable_file, "announces 1000000 vertex");

    // binary little-endian PLY
    bad("truncated_binary.ply", cut(binary_ply(o), 7), P::unreadable_file, "");
    bad("garbage_binary.ply", ply_header("binary_little_endian", "6", "8") + std::string(40, '\xa5'), P::unreadable_file, "");
    bad("nan_binary.ply", binary_ply(octahedron_with(2, 1, nan)), P::invalid_coordinate, "vertex 2 has a non-finite");
    bad("inf_binary.ply", binary_ply(octahedron_with(4, 2, inf)), P::invalid_coordinate, "vertex 4 has a non-finite");
    bad("index_out_of_range_binary.ply", binary_ply(octahedron_with_face(5, {1, 2, 60})), P::index_out_of_range, "");
    bad("negative_index_binary.ply", binary_ply(octahedron_with_face(5, {1, -2, 5})), P::index_out_of_range, "");
    bad("two_vertex_face_binary.ply", binary_ply(octahedron_with_face(1, {2, 1})), P::invalid_face, "face 1 has 2 vertices");
    bad("zero_area_binary.ply", binary_ply(tiny_triangle(), "", "", true), P::zero_area, "area is zero");
    bad("huge_vertex_count_binary.ply", binary_ply(o, huge), P::unreadable_file, "announces 100000000000 vertex");
    bad("huge_face_count_binary.ply", binary_ply(o, "", "4294967295"), P::unreadable_file, "announces 4294967295 face");
    bad("huge_list_binary.ply",
        ply_header("binary_little_endian", "3", "1", "property float x\nproperty float y\nproperty float z\n",
                   "property list uint int vertex_indices\n") +
          std::string(36, '\0') + le(std::uint32_t(4000000000u)) + le(std::int32_t(0)),
        P::unreadable_file, "4000000000");
    bad("truncated_list_count_binary.ply",
        ply_header("binary_little_endian", "3", "0", "property float x\nproperty list uint int extra\n") +
          std::string(8 * 2 + 4, '\0') + std::string(3, '\0'),
        P::unreadable_file, "truncated file: the data of vertex 2 ends early");
    bad("huge_second_list_binary.ply",
        ply_header("binary_little_endian", "3", "2", "property float x\nproperty float y\nproperty float z\n",
                   "property list int int vertex_indices\n") +
          std::string(36, '\0') + le(std::int32_t(3)) + le(std::int32_t(0)) + le(std::int32_t(1)) +
          le(std::int32_t(2)) + le(std::int32_t(175729776)),
        P::unreadable_file, "face 1: a list of 175729776 values");
    bad("vertex_count_mismatch_binary.ply", binary_ply(o, "5"), P::invalid_face, ""); // faces read from vertex data

    // ASCII STL
    bad("empty.stl", "", P::unreadable_file, "the file is empty");
    bad("truncated_ascii.stl", cut(ascii_stl(o), 60), P::unreadable_file, "CGAL cannot parse the file as STL");
    bad("garbage.stl", "solid garbage\nthis is not a mesh\n", P::no_faces, "no faces"); // CGAL: an empty binary STL
    bad("nan_ascii.stl", ascii_stl(octahedron_with(1, 1, nan)), P::invalid_coordinate, "line 12: vertex 4 has a non-finite");
    bad("inf_ascii.stl", ascii_stl(octahedron_with(1, 0, -inf)), P::invalid_coordinate, "non-finite");
    bad("two_vertex_facet_ascii.stl", ascii_stl(octahedron_with_face(0, {0, 2})), P::unreadable_file, "");
    bad("zero_area_ascii.stl", ascii_stl(tiny_triangle()), P::zero_area, "area is zero");
    bad("collinear_ascii.stl", ascii_stl(flat_triangle()), P::no_faces, "degenerate");
    bad("non_utf8_ascii.stl", ascii_stl(o).replace(ascii_stl(o).find("vertex 1") + 7, 1, "\xff"), P::unreadable_file, "");

    // binary STL
    bad("truncated_binary.stl", cut(binary_stl(o), 20), P::unreadable_file, "announces 8 triangles (484 bytes)");
    bad("header_only_binary.stl", std::string(80, '\x01'), P::unreadable_file, "");
    bad("nan_binary.stl", binary_stl(octahedron_with(3, 2, nan)), P::invalid_coordinate, "non-finite");
    bad("inf_binary.stl", binary_stl(octahedron_with(3, 0, inf)), P::invalid_coordinate, "non-finite");
    bad("collinear_binary.stl", binary_stl(flat_triangle()), P::no_faces, "degenerate"); // floats: no zero area
    bad("huge_count_binary.stl", binary_stl(o, 4000000000u), P::unreadable_file, "4000000000 triangles");
    bad("count_mismatch_binary.stl", binary_stl(o, 9), P::unreadable_file, "");
    bad("zero_count_binary.stl", binary_stl(Soup{}, 0), P::no_faces, "no faces");

    // unknown or missing extension
    bad("mesh.xyz", "0 0 0\n1 0 0\n0 1 0\n", P::unknown_format, "unknown format 'xyz'");
    bad("mesh_without_extension", off(o), P::unknown_format, "unknown format ''");
    bad("mesh.off.gz", std::string("\x1f\x8b\x08\0\0\0\0\0", 8), P::unknown_format, "unknown format 'gz'");

    // good but nasty: must read fine
    good("octahedron.off", off(o));
    good("cube.off", off(cube()));
    good("crlf.off", crlf(off(o)));
    good("comments.off", "# an octahedron\nOFF # header\n# counts next\n6 8 0\n" + off(o).substr(10));
    good("upper_case_extension.OFF", off(o));
    good("coloured_vertices.off", [&] {
      std::string s = "COFF\n6 8 0\n";
      for (std::size_t i = 0; i < 6; ++i)
        s += coords(o.points[i]) + (i % 2 ? " 255 128 0 255\n" : " 0.5 0.25 1\n");
      return s + off(o).substr(off(o).find("\n3 ") + 1);
    }());
    good("normals_and_colour_index.off", [&] {
      std::string s = "CNOFF\n6 8 0\n";
      for (std::size_t i = 0; i < 6; ++i)
        s += coords(o.points[i]) + " " + coords(o.points[i]) + " 7\n";
      return s + off(o).substr(off(o).find("\n3 ") + 1);
    }());
    good("homogeneous.off", [&] {
      std::string s = "4OFF\n6 8 0\n";
      for (std::size_t i = 0; i < 6; ++i)
        s += num(2 * o.points[i][0]) + " " + num(2 * o.points[i][1]) + " " + num(2 * o.points[i][2]) + " 2\n";
      return s + off(o).substr(off(o).find("\n3 ") + 1);
    }());
    good("latin1_comment.off", "OFF\n# caf\xe9 \xff\n" + off(o).substr(4));
    good("duplicate_faces_soup.off", [] {
      Soup s = octahedron();
      const auto f = s.faces;
      s.faces.insert(s.faces.end(), f.begin(), f.end());
      return off(s);
    }());
    good("octahedron_binary.off", [] { // big-endian counts, coordinates and faces
      auto be = [](auto v) {
        std::string b = le(v);
        return std::string(b.rbegin(), b.rend());
      };
      std::string s = "OFF BINARY\n" + be(std::int32_t(6)) + be(std::int32_t(8)) + be(std::int32_t(0));
      for (const auto& p : octahedron().points)
        for (double x : p)
          s += be(float(x));
      for (const auto& f : octahedron().faces) {
        s += be(std::int32_t(3));
        for (long long i : f)
          s += be(std::int32_t(i)); // CGAL reads no colour count after a face
      }
      return s;
    }());
    good("octahedron.obj", obj(o));
    good("crlf.obj", crlf(obj(o)));
    good("texture_normal_indices.obj",
         "# with groups, normals and texture coordinates\nmtllib none.mtl\no octahedron\ng all\n" +
           [] {
             std::string s;
             for (const auto& p : octahedron().points)
               s += "v " + coords(p) + "\nvt 0 0\nvn 0 0 1\n";
             for (const auto& f : octahedron().faces)
               s += "f " + std::to_string(f[0] + 1) + "/1/1 " + std::to_string(f[1] + 1) + "/2/2 " +
                    std::to_string(f[2] + 1) + "/3/3\n";
             return s;
           }());
    good("relative_indices.obj", [] {
      std::string s;
      for (const auto& f : octahedron().faces) {
        for (long long i : f)
          s += "v " + coords(octahedron().points[std::size_t(i)]) + "\n";
        s += "f -3 -2 -1\n";
      }
      return s;
    }());
    good("cycling_polygon.obj", [] { // one face that goes round 4 points 250 times
      std::string s = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\nf";
      for (int i = 0; i < 1000; ++i)
        s += " " + std::to_string(1 + i % 4);
      return s + "\n";
    }());
    good("polygon_of_200_corners.obj", [] { // a planar disk of one face: triangulated as a fan
      std::string s;
      for (int i = 0; i < 200; ++i)
        s += "v " + num(std::cos(i * 3.14159265358979 / 100)) + " " + num(std::sin(i * 3.14159265358979 / 100)) + " 0\n";
      s += "f";
      for (int i = 1; i <= 200; ++i)
        s += " " + std::to_string(i);
      return s + "\n";
    }());
    good("octahedron_ascii.ply", ascii_ply(o));
    good("crlf_ascii.ply", crlf(ascii_ply(o)));
    good("extra_properties_ascii.ply", [] {
      std::string s = ply_header("ascii", "6", "8",
                                 "property double x\nproperty double y\nproperty double z\nproperty float nx\n"
                                 "property float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\n"
                                 "property uchar blue\n",
                                 "property list uchar uint vertex_indices\nproperty int flags\n");
      s.insert(s.find("element vertex"), "comment written by a scanner\nobj_info nothing\n");
      for (const auto& p : octahedron().points)
        s += coords(p) + " 0 0 1 255 128 0\n";
      for (const auto& f : octahedron().faces)
        s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " 7\n";
      return s;
    }());
    good("octahedron_binary.ply", binary_ply(o));
    good("extra_element_binary.ply", [] {
      std::string s = ply_header("binary_little_endian", "6", "8",
                                 "property float x\nproperty float y\nproperty float z\nproperty uchar quality\n");
      s.insert(s.find("end_header"), "element edge 1\nproperty int vertex1\nproperty int vertex2\n");
      std::string body;
      for (const auto& p : octahedron().points) {
        for (double x : p)
          body += le(float(x));
        body += le(std::uint8_t(9));
      }
      for (const auto& f : octahedron().faces) {
        body += le(std::uint8_t(3));
        for (long long i : f)
          body += le(std::int32_t(i));
      }
      return s + body + le(std::int32_t(0)) + le(std::int32_t(1));
    }());
    good("octahedron_ascii.stl", ascii_stl(o));
    good("crlf_ascii.stl", ascii_stl(o, "\r\n"));
    good("octahedron_binary.stl", binary_stl(o));
    good("solid_header_binary.stl", binary_stl(o, 8, "solid but binary"));
    return t;
  }();
  return table;
}

} // namespace symaxis_bad_inputs

#endif // SYMAXIS_TEST_BAD_INPUTS_H
