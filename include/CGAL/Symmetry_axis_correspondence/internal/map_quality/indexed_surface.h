// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_INDEXED_SURFACE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_INDEXED_SURFACE_H

// The geometry the quality measures read, by the indices of `Surface_map`: vertex i is the i-th
// of `vertices()`, face j the j-th of `faces()`, and the corners of a face are in the order of
// the barycentric coordinates of a `Face_location` (source(h), target(h), target(next(h))).

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

using Quality_point = std::array<double, 3>;

inline Quality_point quality_cross(const Quality_point& a, const Quality_point& b, const Quality_point& c)
{
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  return {{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx}};
}

inline double quality_norm(const Quality_point& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

inline double quality_dot(const Quality_point& a, const Quality_point& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

struct Quality_surface
{
  std::vector<Quality_point> points;                  // by vertex index
  std::vector<std::array<std::size_t, 3>> triangles;  // corners of each face, location order
  std::vector<double> face_areas;
  std::vector<Quality_point> face_normals;            // unit, zero for a degenerate face
  std::vector<double> vertex_areas;                   // a third of the area of each incident face
  std::vector<std::vector<std::size_t>> neighbours;   // vertices adjacent to each vertex
  double area = 0.0;

  template <class TriangleMesh>
  explicit Quality_surface(const TriangleMesh& tm)
  {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    const auto vpm = get(CGAL::vertex_point, tm);
    std::vector<std::size_t> position(num_vertices(tm), 0);
    std::size_t n = 0;
    for (auto v : vertices(tm)) {
      const std::size_t id = static_cast<std::size_t>(get(vim, v));
      if (id >= position.size())
        throw std::invalid_argument("map quality: vertex indices must be 0..n-1");
      position[id] = n++;
      const auto& p = get(vpm, v);
      points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    }
    auto index = [&](auto v) { return position[static_cast<std::size_t>(get(vim, v))]; };
    vertex_areas.assign(n, 0.0);
    neighbours.resize(n);
    for (auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      const std::array<std::size_t, 3> c = {{index(source(h, tm)), index(target(h, tm)),
                                             index(target(next(h, tm), tm))}};
      triangles.push_back(c);
      const Quality_point cr = quality_cross(points[c[0]], points[c[1]], points[c[2]]);
      const double norm = quality_norm(cr);
      face_areas.push_back(0.5 * norm);
      face_normals.push_back(norm > 0.0 ? Quality_point{{cr[0] / norm, cr[1] / norm, cr[2] / norm}}
                                        : Quality_point{{0.0, 0.0, 0.0}});
      for (int k = 0; k < 3; ++k) {
        vertex_areas[c[k]] += 0.5 * norm / 3.0;
        neighbours[c[k]].push_back(c[(k + 1) % 3]);
        neighbours[c[k]].push_back(c[(k + 2) % 3]);
      }
      area += 0.5 * norm;
    }
    for (auto& a : neighbours) {
      std::sort(a.begin(), a.end());
      a.erase(std::unique(a.begin(), a.end()), a.end());
    }
    if (!(area > 0.0) || !std::isfinite(area))
      throw std::invalid_argument("map quality: a mesh has no area");
  }

  std::size_t number_of_vertices() const { return points.size(); }
};

// The image of one source vertex: the target face, its corners (target vertex indices) and the
// barycentric weights, normalised to sum to 1.
struct Quality_image
{
  std::size_t face = 0;
  std::array<std::size_t, 3> corners{{0, 0, 0}};
  std::array<double, 3> weights{{1.0, 0.0, 0.0}};
  Quality_point point{{0.0, 0.0, 0.0}};
};

// The image of source vertex `i` of `map` on `target`, the geometry of `map.target_mesh()`.
template <class Map>
Quality_image quality_image(const Map& map, std::size_t i, const Quality_surface& target)
{
  const auto& loc = map.image(i);
  Quality_image im;
  im.face = map.target_face_index(loc.first);
  if (im.face >= target.triangles.size())
    throw std::invalid_argument("map quality: an image lies on a face outside the target");
  im.corners = target.triangles[im.face];
  const double sum = loc.second[0] + loc.second[1] + loc.second[2];
  if (!(sum > 0.0) || !std::isfinite(sum))
    throw std::invalid_argument("map quality: the image of source vertex " + std::to_string(i) +
                                " has invalid barycentric coordinates");
  for (int k = 0; k < 3; ++k)
    im.weights[k] = loc.second[k] / sum;
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c)
      im.point[c] += im.weights[k] * target.points[im.corners[k]][c];
  return im;
}

// The images of every source vertex of `map`.
template <class Map>
std::vector<Quality_image> quality_images(const Map& map, const Quality_surface& target)
{
  std::vector<Quality_image> out;
  out.reserve(map.size());
  for (std::size_t i = 0; i < map.size(); ++i)
    out.push_back(quality_image(map, i, target));
  return out;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_INDEXED_SURFACE_H
