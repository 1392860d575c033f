// A generated four-legged shape: a closed, manifold, genus-zero triangle mesh with known limb tips.
#ifndef SYMAXIS_TEST_FOUR_LEGGED_SHAPE_H
#define SYMAXIS_TEST_FOUR_LEGGED_SHAPE_H

#include "test_support.h"

#include <array>
#include <cmath>
#include <vector>

namespace symaxis_test {

struct Four_legged_shape
{
  Mesh mesh;
  std::array<Vector, 4> leg_directions; // unit vectors from the centre
  std::array<Point, 4> leg_tips;        // the extreme vertex of each leg along its direction
};

/// An ellipsoidal body (semi-axes 1.3, 0.75, 0.65) with four legs pointing down and outwards,
/// made as a star-shaped radial function r(u) = r_body(u) + L·Σ_k exp(-(1 - u·l_k)/σ) over the
/// unit sphere, sampled by pushing the vertices of an icosphere of `levels` subdivisions out to
/// radius r(u). A radial graph over the sphere is a closed, genus-zero, embedded manifold with the
/// icosphere's connectivity, whatever the bumps. The shape is mirror-symmetric in x and in y.
inline Four_legged_shape four_legged_shape(int levels = 5, double leg_length = 1.1, double sigma = 0.03)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  icosphere_soup(levels, 1.0, Vector(0, 0, 0), p, t);
  Four_legged_shape s;
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, 1, -1};
  for (int k = 0; k < 4; ++k) {
    Vector l(0.8 * sx[k], 0.45 * sy[k], -1.0);
    s.leg_directions[k] = l / std::sqrt(l.squared_length());
  }
  auto radius = [&](const Vector& u) {
    const double a = 1.3, b = 0.75, c = 0.65;
    double r = 1.0 / std::sqrt((u.x() / a) * (u.x() / a) + (u.y() / b) * (u.y() / b) +
                               (u.z() / c) * (u.z() / c));
    for (int k = 0; k < 4; ++k)
      r += leg_length * std::exp(-(1.0 - u * s.leg_directions[k]) / sigma);
    return r;
  };
  for (Point& q : p) {
    Vector u = q - CGAL::ORIGIN;
    u = u / std::sqrt(u.squared_length());
    q = CGAL::ORIGIN + radius(u) * u;
  }
  s.mesh = mesh_from_soup(p, t);
  for (int k = 0; k < 4; ++k) {
    double best = -1e300;
    for (Mesh::Vertex_index v : s.mesh.vertices()) {
      const double h = (s.mesh.point(v) - CGAL::ORIGIN) * s.leg_directions[k];
      if (h > best) {
        best = h;
        s.leg_tips[k] = s.mesh.point(v);
      }
    }
  }
  return s;
}

} // namespace symaxis_test

#endif // SYMAXIS_TEST_FOUR_LEGGED_SHAPE_H
