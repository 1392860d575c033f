// Writers shared by the symaxis subcommands: JSON values, coloured PLY, CGAL polylines.
#ifndef SYMAXIS_OUTPUT_H
#define SYMAXIS_OUTPUT_H

#include "common.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace symaxis {

/// A double in JSON (non-finite values become null).
inline std::string json_number(double x)
{
  if (!std::isfinite(x))
    return "null";
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// Colour of t in [0, 1] on a blue - cyan - yellow - red ramp.
inline std::array<int, 3> ramp_colour(double t)
{
  t = std::min(1.0, std::max(0.0, t));
  const double r = std::min(1.0, std::max(0.0, 2.0 * t - 0.5));
  const double g = t < 0.5 ? 2.0 * t : 2.0 - 2.0 * t + 0.25 * (1 - t);
  const double b = std::max(0.0, 1.0 - 2.0 * t);
  return {int(255 * r), int(255 * std::min(1.0, g)), int(255 * b)};
}

/// Writes `mesh` as an ASCII PLY with one colour per vertex (vertex index order).
inline void write_coloured_ply(const std::string& file, const Mesh& mesh,
                               const std::vector<std::array<int, 3>>& colours)
{
  std::ofstream out(file);
  if (!out)
    throw std::runtime_error("cannot write " + file);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face "
      << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  out << std::setprecision(17);
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const auto& c = colours[v.idx()];
    out << p.x() << " " << p.y() << " " << p.z() << " " << c[0] << " " << c[1] << " " << c[2]
        << "\n";
  }
  for (auto f : mesh.faces()) {
    out << "3";
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
      out << " " << v.idx();
    out << "\n";
  }
}

/// Writes closed polylines in CGAL's polylines format (one per line: n x y z ..., the first
/// point repeated at the end).
inline void write_closed_polylines(const std::string& file,
                                   const std::vector<std::vector<Point>>& polylines)
{
  std::ofstream out(file);
  if (!out)
    throw std::runtime_error("cannot write " + file);
  out << std::setprecision(17);
  for (const auto& pl : polylines) {
    if (pl.empty())
      continue;
    out << pl.size() + 1;
    for (std::size_t i = 0; i <= pl.size(); ++i) {
      const Point& p = pl[i % pl.size()];
      out << " " << p.x() << " " << p.y() << " " << p.z();
    }
    out << "\n";
  }
}


/// Gives `colour` to vertex `v` of `mesh` and to the vertices within `rings` edges of it.
inline void paint_around(const Mesh& mesh, std::size_t v, const std::array<int, 3>& colour, int rings,
                         std::vector<std::array<int, 3>>& colours)
{
  std::vector<Mesh::Vertex_index> front{Mesh::Vertex_index(Mesh::size_type(v))};
  colours[v] = colour;
  for (int r = 0; r < rings; ++r) {
    std::vector<Mesh::Vertex_index> next;
    for (auto u : front)
      for (auto w : vertices_around_target(mesh.halfedge(u), mesh))
        if (colours[w.idx()] != colour) {
          colours[w.idx()] = colour;
          next.push_back(w);
        }
    front.swap(next);
  }
}

/// Writes meshes `a` and `b` side by side along x (b to the right, a fifth of a's width
/// apart) as one coloured PLY; `colours_a` and `colours_b` are by vertex index of each mesh.
inline void write_side_by_side_ply(const std::string& file, const Mesh& a, const Mesh& b,
                                   const std::vector<std::array<int, 3>>& colours_a,
                                   const std::vector<std::array<int, 3>>& colours_b)
{
  Mesh both;
  const CGAL::Bbox_3 ba = CGAL::Polygon_mesh_processing::bbox(a);
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(b);
  const double dx = ba.xmax() - bb.xmin() + 0.2 * (ba.xmax() - ba.xmin());
  for (auto v : a.vertices())
    both.add_vertex(a.point(v));
  for (auto v : b.vertices())
    both.add_vertex(b.point(v) + Kernel::Vector_3(dx, 0, 0));
  auto add_faces = [&both](const Mesh& m, std::size_t offset) {
    for (auto f : m.faces()) {
      std::vector<Mesh::Vertex_index> vs;
      for (auto v : vertices_around_face(m.halfedge(f), m))
        vs.push_back(Mesh::Vertex_index(Mesh::size_type(v.idx() + offset)));
      both.add_face(vs);
    }
  };
  add_faces(a, 0);
  add_faces(b, num_vertices(a));
  std::vector<std::array<int, 3>> colours(colours_a);
  colours.insert(colours.end(), colours_b.begin(), colours_b.end());
  write_coloured_ply(file, both, colours);
}

} // namespace symaxis

#endif // SYMAXIS_OUTPUT_H
