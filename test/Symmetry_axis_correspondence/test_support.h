// Shared helpers of the test suites: the data folder setting and generated meshes.
#ifndef SYMAXIS_TEST_SUPPORT_H
#define SYMAXIS_TEST_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace symaxis_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Triangle = std::array<std::size_t, 3>;

/// The shared data folder: $SYMAXIS_DATA_DIR, else the CMake setting SYMAXIS_DATA_DIR
/// (default ../shared/data beside the source tree). Empty when it does not exist.
inline std::filesystem::path data_dir()
{
  const char* env = std::getenv("SYMAXIS_DATA_DIR");
  std::filesystem::path dir = env != nullptr ? std::filesystem::path(env)
                                             : std::filesystem::path(SYMAXIS_DEFAULT_DATA_DIR);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    return {};
  return dir;
}

/// Path of `relative` inside the data folder, or skips the current test with a clear message.
#define SYMAXIS_REQUIRE_DATA(var, relative)                                                      \
  std::filesystem::path var;                                                                     \
  do {                                                                                           \
    const std::filesystem::path dir_ = symaxis_test::data_dir();                                 \
    if (dir_.empty())                                                                            \
      GTEST_SKIP() << "shared data folder absent (set SYMAXIS_DATA_DIR): skipping " << relative; \
    var = dir_ / (relative);                                                                     \
    if (!std::filesystem::exists(var))                                                           \
      GTEST_SKIP() << "missing data file " << var.string();                                      \
  } while (false)

/// A folder for files a test writes, under the build tree (or the system temp folder).
inline std::filesystem::path scratch_dir(const std::string& name)
{
  const char* env = std::getenv("SYMAXIS_BINARY_DIR");
  std::filesystem::path dir = (env != nullptr ? std::filesystem::path(env)
                                              : std::filesystem::temp_directory_path()) /
                              "test_scratch" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

/// Triangle soup of a geodesic sphere: icosahedron subdivided `levels` times, projected.
inline void icosphere_soup(int levels, double radius, const Vector& centre,
                           std::vector<Point>& points, std::vector<Triangle>& triangles)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0},   {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t},   {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1},   {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Triangle> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p.push_back({(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2});
      mid.emplace(key, p.size() - 1);
      return p.size() - 1;
    };
    std::vector<Triangle> g;
    for (const Triangle& tr : f) {
      std::size_t a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      g.push_back({tr[0], a, c});
      g.push_back({tr[1], b, a});
      g.push_back({tr[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  const std::size_t offset = points.size();
  for (const auto& q : p) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    points.emplace_back(radius * q[0] / n + centre.x(), radius * q[1] / n + centre.y(),
                        radius * q[2] / n + centre.z());
  }
  for (const Triangle& tr : f)
    triangles.push_back({tr[0] + offset, tr[1] + offset, tr[2] + offset});
}

/// Builds a Surface_mesh from a triangle soup that is known to be an oriented manifold.
inline Mesh mesh_from_soup(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for (const Point& p : points)
    v.push_back(m.add_vertex(p));
  for (const Triangle& t : triangles)
    m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return m;
}

/// The vertex of `m` nearest to `p` (the smallest index on ties).
inline std::size_t nearest_vertex(const Mesh& m, const Point& p)
{
  std::size_t best = 0;
  double bd = std::numeric_limits<double>::infinity();
  for (auto v : m.vertices()) {
    const double d = CGAL::squared_distance(m.point(v), p);
    if (d < bd) {
      bd = d;
      best = v.idx();
    }
  }
  return best;
}

/// A geodesic sphere of 10·4^levels + 2 vertices.
inline Mesh icosphere(int levels, double radius = 1.0)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  icosphere_soup(levels, radius, Vector(0, 0, 0), p, t);
  return mesh_from_soup(p, t);
}

/// Torus soup (genus one) with `nu` x `nv` vertices.
inline void torus_soup(std::size_t nu, std::size_t nv, double R, double r,
                       std::vector<Point>& points, std::vector<Triangle>& triangles)
{
  const double two_pi = 2.0 * std::acos(-1.0);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const double u = two_pi * double(i) / double(nu), w = two_pi * double(j) / double(nv);
      points.emplace_back((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
                          r * std::sin(w));
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

/// Open cylinder soup (two boundary loops), `nu` around, `nh` rings.
inline void open_cylinder_soup(std::size_t nu, std::size_t nh, std::vector<Point>& points,
                               std::vector<Triangle>& triangles)
{
  const double two_pi = 2.0 * std::acos(-1.0);
  for (std::size_t k = 0; k < nh; ++k)
    for (std::size_t i = 0; i < nu; ++i) {
      const double u = two_pi * double(i) / double(nu);
      points.emplace_back(std::cos(u), std::sin(u), double(k) / double(nh - 1) * 2.0);
    }
  for (std::size_t k = 0; k + 1 < nh; ++k)
    for (std::size_t i = 0; i < nu; ++i) {
      const std::size_t a = k * nu + i, b = k * nu + (i + 1) % nu;
      const std::size_t c = (k + 1) * nu + (i + 1) % nu, d = (k + 1) * nu + i;
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
}

} // namespace symaxis_test

#endif // SYMAXIS_TEST_SUPPORT_H
