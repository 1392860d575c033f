// Writers shared by the symaxis subcommands: JSON values, coloured PLY, CGAL polylines.
#ifndef SYMAXIS_OUTPUT_H
#define SYMAXIS_OUTPUT_H

#include "common.h"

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

} // namespace symaxis

#endif // SYMAXIS_OUTPUT_H
