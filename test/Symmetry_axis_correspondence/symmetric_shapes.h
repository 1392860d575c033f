// Generated shapes with known reflective symmetries (and without any), random rigid motions,
// and a brute-force scan of the reflection planes of a mesh, for the symmetry-axis tests.
#ifndef SYMAXIS_TEST_SYMMETRIC_SHAPES_H
#define SYMAXIS_TEST_SYMMETRIC_SHAPES_H

#include "test_support.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace symaxis_test {

using Vec3 = std::array<double, 3>;

inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 normalized3(const Vec3& a)
{
  const double n = std::sqrt(dot3(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

/// Angle in degrees between two planes given by their normals (the sign of a normal is free).
inline double plane_angle_degrees(const Vec3& a, const Vec3& b)
{
  const double c = std::min(1.0, std::abs(dot3(normalized3(a), normalized3(b))));
  return std::acos(c) * 180.0 / std::acos(-1.0);
}

/// A rotation followed by a translation: x -> R x + t.
struct Rigid_motion
{
  std::array<Vec3, 3> R = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; // rows
  Vec3 t = {0, 0, 0};

  Vec3 rotate(const Vec3& x) const { return {dot3(R[0], x), dot3(R[1], x), dot3(R[2], x)}; }
  Vec3 rotate_back(const Vec3& x) const
  {
    return {R[0][0] * x[0] + R[1][0] * x[1] + R[2][0] * x[2],
            R[0][1] * x[0] + R[1][1] * x[1] + R[2][1] * x[2],
            R[0][2] * x[0] + R[1][2] * x[1] + R[2][2] * x[2]};
  }
  Point operator()(const Point& p) const
  {
    const Vec3 r = rotate({p.x(), p.y(), p.z()});
    return Point(r[0] + t[0], r[1] + t[1], r[2] + t[2]);
  }
  /// the plane n.x = d of the moved shape -> the same plane of the unmoved shape
  void plane_back(const Vec3& n, double d, Vec3& n0, double& d0) const
  {
    n0 = rotate_back(n);
    d0 = d - dot3(n, t);
  }
};

/// A uniformly random rotation (from a random unit quaternion, Shoemake's method) and a
/// translation of each coordinate uniform in [-max_translation, max_translation].
inline Rigid_motion random_rigid_motion(std::mt19937& gen, double max_translation)
{
  std::uniform_real_distribution<double> u01(0.0, 1.0), ut(-max_translation, max_translation);
  const double two_pi = 2.0 * std::acos(-1.0);
  const double u1 = u01(gen), u2 = u01(gen), u3 = u01(gen);
  const double w = std::sqrt(1 - u1) * std::sin(two_pi * u2), x = std::sqrt(1 - u1) * std::cos(two_pi * u2);
  const double y = std::sqrt(u1) * std::sin(two_pi * u3), z = std::sqrt(u1) * std::cos(two_pi * u3);
  Rigid_motion m;
  m.R = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  m.t = {ut(gen), ut(gen), ut(gen)};
  return m;
}

/// A copy of `m` moved by `motion` (same connectivity and vertex order).
inline Mesh moved(const Mesh& m, const Rigid_motion& motion)
{
  Mesh r = m;
  for (Mesh::Vertex_index v : r.vertices())
    r.point(v) = motion(r.point(v));
  return r;
}

/// A Gaussian bump of the radial function: height * exp(-|u - centre|^2 / (2 width^2)).
struct Bump
{
  Vec3 centre; // unit
  double height;
  double width;
};

/// An icosphere of `levels` subdivisions whose vertex in direction u is pushed to radius
/// r(u) = 1 + sum of the bumps, then scaled per axis by `scale`: a star-shaped radial graph, so a
/// closed embedded genus-zero manifold with the icosphere's connectivity. The icosphere's vertex
/// set is symmetric about the three coordinate planes, so if r is symmetric about one of them the
/// mesh is exactly symmetric (vertex to vertex).
inline Mesh bumpy_icosphere(int levels, const std::vector<Bump>& bumps, const Vec3& scale = {1, 1, 1})
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  icosphere_soup(levels, 1.0, Vector(0, 0, 0), p, t);
  for (Point& q : p) {
    const Vec3 u = normalized3({q.x(), q.y(), q.z()});
    double r = 1.0;
    for (const Bump& b : bumps) {
      const Vec3 d = {u[0] - b.centre[0], u[1] - b.centre[1], u[2] - b.centre[2]};
      r += b.height * std::exp(-dot3(d, d) / (2 * b.width * b.width));
    }
    q = Point(scale[0] * r * u[0], scale[1] * r * u[1], scale[2] * r * u[2]);
  }
  return mesh_from_soup(p, t);
}

inline Vec3 random_unit_vector(std::mt19937& gen)
{
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3 v = {g(gen), g(gen), g(gen)};
    if (dot3(v, v) > 1e-6)
      return normalized3(v);
  }
}

/// Bumps mirror-symmetric about the plane x = 0: `pairs` pairs (x, y, z) / (-x, y, z) with
/// |x| >= 0.3, and `on_plane` bumps centred on the plane; long narrow ones (limbs), so that other
/// planes are far from symmetries (checked by the tests with `scan_reflection_planes`).
inline std::vector<Bump> mirror_bumps(std::mt19937& gen, int pairs, int on_plane)
{
  std::uniform_real_distribution<double> height(1.5, 3.0), width(0.15, 0.2);
  std::vector<Bump> bumps;
  for (int k = 0; k < pairs; ++k) {
    Vec3 c = random_unit_vector(gen);
    while (std::abs(c[0]) < 0.3)
      c = random_unit_vector(gen);
    const double h = height(gen), w = width(gen);
    bumps.push_back({c, h, w});
    bumps.push_back({{-c[0], c[1], c[2]}, h, w});
  }
  for (int k = 0; k < on_plane; ++k) {
    Vec3 c = random_unit_vector(gen);
    c = normalized3({0, c[1], c[2]});
    bumps.push_back({c, height(gen), width(gen)});
  }
  return bumps;
}

/// A closed tube (capped by cones) around `turns` turns of a right-handed helix of radius 1 and
/// the given pitch along z: a chiral surface, so it has no reflective symmetry at all (its mirror
/// image is the left-handed helix). `rings` rings of `around` vertices, tube radius `r`.
inline Mesh helix_tube(double turns, double pitch, double r, std::size_t rings, std::size_t around)
{
  const double two_pi = 2.0 * std::acos(-1.0);
  const double a = 1.0, b = pitch / two_pi, L = std::sqrt(a * a + b * b);
  std::vector<Point> p;
  std::vector<Triangle> t;
  auto centre = [&](double s) { return Vec3{a * std::cos(s), a * std::sin(s), b * s}; };
  for (std::size_t k = 0; k < rings; ++k) {
    const double s = two_pi * turns * double(k) / double(rings - 1);
    const Vec3 c = centre(s);
    // Frenet frame of the helix: T, N (towards the axis), B = T x N
    const Vec3 T = {-a * std::sin(s) / L, a * std::cos(s) / L, b / L};
    const Vec3 N = {-std::cos(s), -std::sin(s), 0};
    const Vec3 B = {T[1] * N[2] - T[2] * N[1], T[2] * N[0] - T[0] * N[2], T[0] * N[1] - T[1] * N[0]};
    for (std::size_t i = 0; i < around; ++i) {
      const double u = two_pi * double(i) / double(around);
      p.emplace_back(c[0] + r * (std::cos(u) * N[0] + std::sin(u) * B[0]),
                     c[1] + r * (std::cos(u) * N[1] + std::sin(u) * B[1]),
                     c[2] + r * (std::cos(u) * N[2] + std::sin(u) * B[2]));
    }
  }
  // N x B = T: (d/du) x (d/ds) points outward for the order (k,i) (k,i+1) (k+1,i+1)
  for (std::size_t k = 0; k + 1 < rings; ++k)
    for (std::size_t i = 0; i < around; ++i) {
      const std::size_t i1 = (i + 1) % around;
      t.push_back({k * around + i, k * around + i1, (k + 1) * around + i1});
      t.push_back({k * around + i, (k + 1) * around + i1, (k + 1) * around + i});
    }
  for (int end = 0; end < 2; ++end) {
    const double s = end == 0 ? 0.0 : two_pi * turns;
    const Vec3 c = centre(s);
    const Vec3 T = {-a * std::sin(s) / L, a * std::cos(s) / L, b / L};
    const double sign = end == 0 ? -1.0 : 1.0;
    p.emplace_back(c[0] + sign * r * T[0], c[1] + sign * r * T[1], c[2] + sign * r * T[2]);
    const std::size_t apex = p.size() - 1, ring = end == 0 ? 0 : (rings - 1) * around;
    for (std::size_t i = 0; i < around; ++i) {
      const std::size_t i1 = (i + 1) % around;
      if (end == 0)
        t.push_back({apex, ring + i1, ring + i});
      else
        t.push_back({apex, ring + i, ring + i1});
    }
  }
  return mesh_from_soup(p, t);
}

/// The reflection plane of best delta among planes through the area centroid (every symmetry
/// plane of a surface passes through it), found independently of the library: a scan of
/// `directions` normals (a Fibonacci hemisphere) followed by a local pattern search from the
/// ten best. delta(n) is the mean distance between reflected area-uniform surface samples and the
/// surface, over sqrt(area). `excluded` / `exclusion_degrees`: normals within that angle of
/// `excluded` are skipped (to ask for the best *other* plane).
struct Plane_scan_result
{
  Vec3 normal = {1, 0, 0};
  double delta = 0;
};

inline Plane_scan_result scan_reflection_planes(const Mesh& m, std::size_t directions,
                                                std::size_t samples, const Vec3* excluded = nullptr,
                                                double exclusion_degrees = 0)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree(faces(m).first, faces(m).second, m);
  tree.accelerate_distance_queries();
  const double area = PMP::area(m);
  // area centroid and area-uniform samples
  std::vector<double> cdf;
  std::vector<std::array<Point, 3>> tri;
  Vec3 c = {0, 0, 0};
  double total = 0;
  for (auto f : faces(m)) {
    const auto h = halfedge(f, m);
    const std::array<Point, 3> t = {m.point(source(h, m)), m.point(target(h, m)),
                                    m.point(target(next(h, m), m))};
    const double a = std::sqrt(CGAL::squared_area(t[0], t[1], t[2]));
    total += a;
    for (int i = 0; i < 3; ++i) {
      c[0] += a * t[i].x() / 3;
      c[1] += a * t[i].y() / 3;
      c[2] += a * t[i].z() / 3;
    }
    tri.push_back(t);
    cdf.push_back(total);
  }
  c = {c[0] / total, c[1] / total, c[2] / total};
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Point> pts;
  for (std::size_t i = 0; i < samples; ++i) {
    const std::size_t f = std::min<std::size_t>(
      std::size_t(std::upper_bound(cdf.begin(), cdf.end(), u01(gen) * total) - cdf.begin()), tri.size() - 1);
    double a = u01(gen), b = u01(gen);
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const auto& t = tri[f];
    pts.push_back(t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]));
  }
  auto delta = [&](const Vec3& n) {
    const double d = dot3(n, c);
    double sum = 0;
    for (const Point& p : pts) {
      const double s = 2 * (n[0] * p.x() + n[1] * p.y() + n[2] * p.z() - d);
      sum += std::sqrt(tree.squared_distance(Point(p.x() - s * n[0], p.y() - s * n[1], p.z() - s * n[2])));
    }
    return sum / double(pts.size()) / std::sqrt(area);
  };
  auto allowed = [&](const Vec3& n) {
    return excluded == nullptr || plane_angle_degrees(n, *excluded) > exclusion_degrees;
  };
  std::vector<Plane_scan_result> scanned;
  const double golden = std::acos(-1.0) * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < directions; ++i) {
    const double z = 1.0 - (double(i) + 0.5) / double(directions); // hemisphere z > 0
    const double r = std::sqrt(1 - z * z);
    const Vec3 n = {r * std::cos(golden * double(i)), r * std::sin(golden * double(i)), z};
    if (allowed(n))
      scanned.push_back({n, delta(n)});
  }
  std::sort(scanned.begin(), scanned.end(),
            [](const Plane_scan_result& a, const Plane_scan_result& b) { return a.delta < b.delta; });
  Plane_scan_result best = scanned.front();
  const double spacing = std::sqrt(2.0 * std::acos(-1.0) / double(directions)); // radians
  for (std::size_t k = 0; k < std::min<std::size_t>(10, scanned.size()); ++k) {
    Plane_scan_result cur = scanned[k];
    for (double step = spacing; step > 1e-3; step /= 2) {
      bool improved = true;
      while (improved) {
        improved = false;
        // two directions orthogonal to the normal
        Vec3 a = std::abs(cur.normal[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const double ad = dot3(a, cur.normal);
        a = normalized3({a[0] - ad * cur.normal[0], a[1] - ad * cur.normal[1], a[2] - ad * cur.normal[2]});
        const Vec3 b = {cur.normal[1] * a[2] - cur.normal[2] * a[1], cur.normal[2] * a[0] - cur.normal[0] * a[2],
                        cur.normal[0] * a[1] - cur.normal[1] * a[0]};
        for (int s = 0; s < 4 && !improved; ++s) {
          const double ca = (s == 0 ? 1 : s == 1 ? -1 : 0) * step, cb = (s == 2 ? 1 : s == 3 ? -1 : 0) * step;
          const Vec3 n = normalized3({cur.normal[0] + ca * a[0] + cb * b[0], cur.normal[1] + ca * a[1] + cb * b[1],
                                      cur.normal[2] + ca * a[2] + cb * b[2]});
          if (!allowed(n))
            continue;
          const double dn = delta(n);
          if (dn < cur.delta) {
            cur = {n, dn};
            improved = true;
          }
        }
      }
    }
    if (cur.delta < best.delta)
      best = cur;
  }
  return best;
}

} // namespace symaxis_test

#endif // SYMAXIS_TEST_SYMMETRIC_SHAPES_H
