// Conformal toolkit: Möbius transformations, mid-edge flattening, triplet maps.
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Mid_edge_flattening.h>
#include <CGAL/Symmetry_axis_correspondence/Mobius_transformation.h>
#include <CGAL/Symmetry_axis_correspondence/internal/planar_kd_tree.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <complex>
#include <numeric>
#include <random>

namespace {

using namespace symaxis_test;
namespace SAC = CGAL::Symmetry_axis_correspondence;
namespace PMP = CGAL::Polygon_mesh_processing;
using Complex = std::complex<double>;
using Flattening = SAC::Mid_edge_flattening<Mesh>;
using Map = SAC::Conformal_map<Mesh>;

// an ellipsoid whose triangulation is mirror symmetric under x -> -x
Mesh ellipsoid(int levels, double a, double b, double c)
{
  Mesh m = icosphere(levels);
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    m.point(v) = Point(a * p.x(), b * p.y(), c * p.z());
  }
  return m;
}

TEST(Conformal, MobiusThreePairsExactAndRoundTrips)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Complex, 3> z, w;
    for (int k = 0; k < 3; ++k) {
      z[k] = Complex(u(rng), u(rng));
      w[k] = Complex(u(rng), u(rng));
    }
    const SAC::Mobius_transformation m = SAC::Mobius_transformation::from_three_pairs(z, w);
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(std::abs(m(z[k]) - w[k]), 1e-9 * (1.0 + std::abs(w[k])));
    const SAC::Mobius_transformation id = m.inverse().compose(m);
    const SAC::Mobius_transformation mm = m.compose(m.inverse());
    for (int k = 0; k < 5; ++k) {
      const Complex q(u(rng), u(rng));
      EXPECT_LT(std::abs(id(q) - q), 1e-9 * (1.0 + std::abs(q)));
      EXPECT_LT(std::abs(mm(q) - q), 1e-9 * (1.0 + std::abs(q)));
      EXPECT_LT(std::abs(m.inverse()(m(q)) - q), 1e-9 * (1.0 + std::abs(q)));
      // derivative against a finite difference
      const Complex h(1e-6, 0.0);
      const Complex fd = (m(q + h) - m(q - h)) / (2.0 * h.real());
      EXPECT_LT(std::abs(fd - m.derivative(q)), 1e-4 * (1.0 + std::abs(fd)));
    }
  }
}

TEST(Conformal, MobiusLeastSquaresRecoversExactTransformation)
{
  const SAC::Mobius_transformation truth(Complex(1.0, 2.0), Complex(-0.5, 0.1), Complex(0.3, -0.2), Complex(2.0, 0.5));
  std::vector<Complex> z, w;
  for (int k = 0; k < 8; ++k) {
    z.emplace_back(std::cos(k * 0.7) * (1 + k), std::sin(k * 1.3));
    w.push_back(truth(z.back()));
  }
  const SAC::Mobius_transformation fit = SAC::Mobius_transformation::least_squares(z, w);
  for (double t = -2.0; t <= 2.0; t += 0.5) {
    const Complex q(t, 0.3 * t + 0.1);
    EXPECT_LT(std::abs(fit(q) - truth(q)), 1e-9 * (1.0 + std::abs(truth(q))));
  }
  EXPECT_THROW(SAC::Mobius_transformation::from_three_pairs({{Complex(0), Complex(0), Complex(1)}},
                                                            {{Complex(0), Complex(1), Complex(2)}}),
               std::invalid_argument);
}

// The point location's k-nearest search returns the k nearest points, nearest first, as a
// brute-force sort does: on clustered points spread over many orders of magnitude (as the
// images of a flattening are), with duplicates, and for k from 1 to more than the points.
TEST(Conformal, PlanarKdTreeFindsTheNearestPoints)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (std::size_t n : {std::size_t(1), std::size_t(5), std::size_t(9), std::size_t(300), std::size_t(5000)}) {
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double scale = std::exp(4.0 * normal(rng)); // scales from 1e-7 to 1e7
      x[i] = scale * uniform(rng);
      y[i] = scale * uniform(rng);
      if (i % 17 == 3 && i > 0) { // exact duplicates
        x[i] = x[i - 1];
        y[i] = y[i - 1];
      }
    }
    const SAC::internal::Planar_kd_tree tree(x, y);
    ASSERT_EQ(tree.size(), n);
    for (int q = 0; q < 200; ++q) {
      const double s = std::exp(4.0 * normal(rng));
      const double qx = s * uniform(rng), qy = s * uniform(rng);
      std::vector<double> d(n);
      for (std::size_t i = 0; i < n; ++i)
        d[i] = (x[i] - qx) * (x[i] - qx) + (y[i] - qy) * (y[i] - qy);
      std::vector<double> sorted = d;
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t k : {std::size_t(1), std::size_t(8), std::size_t(32), std::size_t(64)}) {
        std::array<std::size_t, 64> out;
        const std::size_t found = tree.nearest(qx, qy, k, out.data());
        ASSERT_EQ(found, (std::min)(k, n));
        for (std::size_t j = 0; j < found; ++j) {
          ASSERT_LT(out[j], n);
          EXPECT_EQ(d[out[j]], sorted[j]) << "n " << n << " k " << k << " rank " << j;
        }
        std::vector<std::size_t> ids(out.begin(), out.begin() + found);
        std::sort(ids.begin(), ids.end());
        EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end()) << "a point returned twice";
      }
    }
  }
}

TEST(Conformal, FlatteningIsConsistentAndLocateInvertsImage)
{
  const Mesh m = ellipsoid(4, 1.5, 1.0, 0.7);
  const Flattening flat(m, *m.faces().begin());
  EXPECT_EQ(flat.number_of_fold_overs(), 0u);
  EXPECT_LT(flat.conjugate_residual(), 1e-8);
  // the geodesic sphere is Delaunay; stretching it into the ellipsoid makes some edges not
  const Mesh sphere = icosphere(4);
  const Flattening round(sphere, *sphere.faces().begin());
  EXPECT_EQ(round.number_of_non_delaunay_edges(), 0u);
  EXPECT_EQ(round.number_of_fold_overs(), 0u);
  EXPECT_GT(flat.number_of_non_delaunay_edges(), 0u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Mesh::Face_index f(static_cast<Mesh::size_type>(1 + rng() % (m.number_of_faces() - 1)));
    double b0 = u(rng), b1 = u(rng);
    if (b0 + b1 > 1.0) {
      b0 = 1.0 - b0;
      b1 = 1.0 - b1;
    }
    const Flattening::Face_location loc{f, {{b0, b1, 1.0 - b0 - b1}}};
    const Flattening::Face_location back = flat.locate(flat.image(loc));
    worst = std::max(worst, std::sqrt(CGAL::to_double(
                              CGAL::squared_distance(PMP::construct_point(loc, m), PMP::construct_point(back, m)))));
  }
  // exact inside mid-edge triangles; in the vertex corners the neighbouring faces' affine
  // extensions overlap by a fraction of an edge
  const double edge = 2.0 * std::sqrt(PMP::area(m) / m.number_of_faces());
  EXPECT_LT(worst, 0.35 * edge);
  std::cout << "  locate(image(p)) worst " << worst / edge << " edge lengths\n";
}

TEST(Conformal, TripletIdentityMapIsIdentity)
{
  const Mesh m = ellipsoid(4, 1.5, 1.0, 0.7);
  Mesh moved = m; // a rigid motion: rotation about z and a translation
  const double c = std::cos(0.8), s = std::sin(0.8);
  for (auto v : moved.vertices()) {
    const Point& p = moved.point(v);
    moved.point(v) = Point(c * p.x() - s * p.y() + 3.0, s * p.x() + c * p.y() - 1.0, p.z() + 0.5);
  }
  const Flattening f1(m, *m.faces().begin());
  const Flattening f2(moved, Mesh::Face_index(100));
  const std::array<std::size_t, 3> tri{{nearest_vertex(m, Point(1.5, 0, 0)), nearest_vertex(m, Point(0, 1, 0)),
                                        nearest_vertex(m, Point(0, 0, -0.7))}};
  const std::optional<Map> map = Map::from_triplet(f1, f2, tri, tri);
  ASSERT_TRUE(map.has_value());
  const double scale = std::sqrt(PMP::area(m));
  double sum = 0.0, worst = 0.0, confidence = 0.0;
  for (auto v : m.vertices()) {
    const Flattening::Face_location img = (*map)(v.idx());
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(PMP::construct_point(img, moved), moved.point(v))));
    sum += d;
    worst = std::max(worst, d);
    confidence += map->confidence(v.idx(), img);
  }
  const double n = static_cast<double>(m.number_of_vertices());
  std::cout << "  identity triplet map: mean " << sum / n / scale << " max " << worst / scale
            << " confidence " << confidence / n << "\n";
  EXPECT_LT(sum / n / scale, 0.01);
  EXPECT_LT(worst / scale, 0.05);
  EXPECT_GT(confidence / n, 0.95);
}

TEST(Conformal, ReflectedTripletMapIsTheMirror)
{
  const Mesh m = ellipsoid(4, 1.5, 1.0, 0.7);
  const Flattening f(m, Mesh::Face_index(7));
  // a on the plane x = 0, b and c mirror images
  const std::size_t a = nearest_vertex(m, Point(0, 1, 0));
  const std::size_t b = nearest_vertex(m, Point(1.5, 0, 0)), c = nearest_vertex(m, Point(-1.5, 0, 0));
  const std::optional<Map> mirror = Map::from_triplet(f, f, {{a, b, c}}, {{a, c, b}}, true);
  const std::optional<Map> plain = Map::from_triplet(f, f, {{a, b, c}}, {{a, c, b}}, false);
  ASSERT_TRUE(mirror && plain);
  const double scale = std::sqrt(PMP::area(m));
  double err_mirror = 0.0, err_plain = 0.0, conf_mirror = 0.0, conf_plain = 0.0;
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    const Point target(-p.x(), p.y(), p.z());
    const auto im = (*mirror)(v.idx());
    const auto ip = (*plain)(v.idx());
    err_mirror += std::sqrt(CGAL::to_double(CGAL::squared_distance(PMP::construct_point(im, m), target)));
    err_plain += std::sqrt(CGAL::to_double(CGAL::squared_distance(PMP::construct_point(ip, m), target)));
    conf_mirror += mirror->confidence(v.idx(), im);
    conf_plain += plain->confidence(v.idx(), ip);
  }
  const double n = static_cast<double>(m.number_of_vertices());
  std::cout << "  reflection: mean error " << err_mirror / n / scale << " (confidence " << conf_mirror / n
            << "); orientation-preserving map with the same triplet: " << err_plain / n / scale
            << " (confidence " << conf_plain / n << ")\n";
  EXPECT_LT(err_mirror / n / scale, 0.01);
  // the orientation-preserving map through the same triplet is the half-turn about the y axis
  // (also an isometry of the ellipsoid), not the mirror
  EXPECT_GT(err_plain / n / scale, 0.1);
  EXPECT_GT(conf_mirror / n, 0.95);
}

} // namespace
