// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANTISYMMETRIC_FIELD_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANTISYMMETRIC_FIELD_H

// The sides of a reflective self-map r from the lowest antisymmetric eigenfunction of the
// Laplacian: the smallest eigenpair of K g = lambda M g with
//   K = L + mu (I + P)^T M (I + P),   (P g)(v) = g(r(v)),
// L the cotangent stiffness matrix and M the lumped mass of the mesh scaled to unit area. For an
// exact reflection of a genus-zero surface the fixed set is one closed curve cutting it into two
// discs that r swaps; the antisymmetric functions are the odd extensions of functions vanishing
// on that curve, and the lowest one is the first Dirichlet mode of a half, of one sign on each
// half (Courant). Its sign gives the sides. Unlike a flood over d(v, r(v)), it averages the map
// over the whole surface: a patch where r is wrong or where d(v, r(v)) dips off the axis only
// pulls the function towards zero there, and does not reroute the boundary.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Antisymmetric_field_settings
{
  double penalty = 1000.0;      // mu, for the mesh scaled to unit area
  std::size_t block = 3;        // vectors of the inverse subspace iteration
  std::size_t iterations = 12;  // inverse iterations
};

struct Antisymmetric_field
{
  std::vector<double> values; // g, M-normalised (unit area)
  double eigenvalue = 0;      // g^T K g
  double antisymmetry = 0;    // |g + P g|_M^2, 0 for an exact reflection
};

// The lowest antisymmetric eigenfunction of the self-map `map` (vertex indices in the order of
// vertices(tm)). Deterministic: one sparse factorisation and sequential solves.
template <class TriangleMesh, class Point>
Antisymmetric_field antisymmetric_eigenfunction(const TriangleMesh& tm, const std::vector<Point>& positions,
                                                const std::vector<std::size_t>& map,
                                                const Antisymmetric_field_settings& s = {})
{
  using Matrix = Eigen::SparseMatrix<double>;
  const std::size_t n = positions.size();
  if (map.size() != n)
    throw std::invalid_argument("antisymmetric_eigenfunction: the map does not cover the vertices");
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::array<double, 3>> p(n);
  for (std::size_t i = 0; i < n; ++i)
    p[i] = {CGAL::to_double(positions[i].x()), CGAL::to_double(positions[i].y()), CGAL::to_double(positions[i].z())};

  auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  auto cross_norm = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    return std::sqrt(x * x + y * y + z * z);
  };

  // cotangent stiffness and lumped mass; the stiffness is scale-free, the mass is scaled to
  // unit total area so that mu and the eigenvalues do not depend on the mesh's size
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(num_faces(tm) * 12 + 4 * n);
  std::vector<double> mass(n, 0.0);
  double area = 0;
  for (auto f : faces(tm)) {
    std::array<std::size_t, 3> c;
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, tm), tm))
      c[k++] = std::size_t(get(vim, v));
    const double a2 = cross_norm(sub(p[c[1]], p[c[0]]), sub(p[c[2]], p[c[0]]));
    area += 0.5 * a2;
    for (int i = 0; i < 3; ++i)
      mass[c[i]] += a2 / 6.0;
    if (a2 <= 0.0)
      continue;
    for (int i = 0; i < 3; ++i) {
      // the angle at corner i weighs the opposite edge (j, l)
      const std::size_t ci = c[i], cj = c[(i + 1) % 3], cl = c[(i + 2) % 3];
      const double w = 0.5 * dot(sub(p[cj], p[ci]), sub(p[cl], p[ci])) / a2;
      t.emplace_back(Eigen::Index(cj), Eigen::Index(cl), -w);
      t.emplace_back(Eigen::Index(cl), Eigen::Index(cj), -w);
      t.emplace_back(Eigen::Index(cj), Eigen::Index(cj), w);
      t.emplace_back(Eigen::Index(cl), Eigen::Index(cl), w);
    }
  }
  if (!(area > 0.0))
    throw std::invalid_argument("antisymmetric_eigenfunction: the mesh has no area");
  for (double& m : mass)
    m /= area;
  // mu (I + P)^T M (I + P): for each v the term mu m_v (g_v + g_r(v))^2
  for (std::size_t v = 0; v < n; ++v) {
    const std::size_t w = map[v];
    if (w >= n)
      throw std::invalid_argument("antisymmetric_eigenfunction: an image is not a vertex");
    const double c = s.penalty * mass[v];
    t.emplace_back(Eigen::Index(v), Eigen::Index(v), c);
    t.emplace_back(Eigen::Index(w), Eigen::Index(w), c);
    t.emplace_back(Eigen::Index(v), Eigen::Index(w), c);
    t.emplace_back(Eigen::Index(w), Eigen::Index(v), c);
  }
  Matrix K(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  K.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Matrix> ldlt(K);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("antisymmetric_eigenfunction: factorisation failed");

  // inverse subspace iteration, M-orthonormalised, then Rayleigh-Ritz in the block
  const Eigen::Index nb = Eigen::Index(std::max<std::size_t>(1, s.block));
  Eigen::Map<const Eigen::VectorXd> m(mass.data(), static_cast<Eigen::Index>(n));
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), nb);
  // start: deterministic smooth functions of the positions (x, y, z, then products)
  for (std::size_t i = 0; i < n; ++i)
    for (Eigen::Index b = 0; b < nb; ++b)
      X(Eigen::Index(i), b) = b < 3 ? p[i][std::size_t(b)] : p[i][std::size_t(b % 3)] * p[i][std::size_t((b + 1) % 3)];
  auto orthonormalise = [&](Eigen::MatrixXd& Y) {
    // modified Gram-Schmidt in the M inner product
    for (Eigen::Index b = 0; b < Y.cols(); ++b) {
      for (Eigen::Index c = 0; c < b; ++c)
        Y.col(b) -= (Y.col(c).cwiseProduct(m)).dot(Y.col(b)) * Y.col(c);
      const double nrm = std::sqrt((Y.col(b).cwiseProduct(m)).dot(Y.col(b)));
      if (nrm > 0)
        Y.col(b) /= nrm;
    }
  };
  orthonormalise(X);
  for (std::size_t it = 0; it < s.iterations; ++it) {
    Eigen::MatrixXd MX = m.asDiagonal() * X;
    X = ldlt.solve(MX);
    orthonormalise(X);
  }
  const Eigen::MatrixXd KX = K * X;
  const Eigen::MatrixXd H = X.transpose() * KX; // X is M-orthonormal: the projected problem is standard
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
  const Eigen::VectorXd g = X * es.eigenvectors().col(0);
  Antisymmetric_field out;
  out.values.assign(g.data(), g.data() + g.size());
  out.eigenvalue = es.eigenvalues()[0];
  for (std::size_t v = 0; v < n; ++v) {
    const double r = out.values[v] + out.values[map[v]];
    out.antisymmetry += mass[v] * r * r;
  }
  return out;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANTISYMMETRIC_FIELD_H
