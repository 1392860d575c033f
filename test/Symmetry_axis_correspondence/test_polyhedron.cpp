// The stages are generic: Polyhedron_3 gives the same results as Surface_mesh.
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <map>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using namespace symaxis_test;

TEST(Polyhedron, SymmetryAxesMatchSurfaceMesh)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  // an ellipsoid with one bump off its planes but on the plane x = 0: one symmetry plane
  Mesh sm = icosphere(4);
  for (auto v : sm.vertices()) {
    const Point p = sm.point(v);
    const double bump = std::exp(-((p.y() - 0.6) * (p.y() - 0.6) + (p.z() - 0.5) * (p.z() - 0.5)) * 8);
    const double s = 1.0 + 0.3 * bump;
    sm.point(v) = Point(1.3 * p.x() * s, 0.8 * p.y() * s, 0.55 * p.z() * s);
  }
  Polyhedron poly;
  CGAL::copy_face_graph(sm, poly);

  std::vector<SAC::Symmetry_axis<Point>> a_sm, a_poly;
  SAC::extract_symmetry_axes(sm, std::back_inserter(a_sm),
                             SAC::parameters::number_of_work_vertices(std::size_t(2562)));
  SAC::extract_symmetry_axes(poly, std::back_inserter(a_poly),
                             SAC::parameters::number_of_work_vertices(std::size_t(2562)));
  ASSERT_FALSE(a_sm.empty());
  ASSERT_EQ(a_sm.size(), a_poly.size());
  // The two structures list faces in different orders, so the surface samples differ and the
  // planes agree to sampling precision; the maps then agree but for near-ties.
  for (std::size_t k = 0; k < a_sm.size(); ++k) {
    const auto& p = *a_sm[k].plane;
    const auto& q = *a_poly[k].plane;
    const double c =
      std::abs(p.normal[0] * q.normal[0] + p.normal[1] * q.normal[1] + p.normal[2] * q.normal[2]);
    EXPECT_LT(std::acos(std::min(1.0, c)) * 180.0 / CGAL_PI, 0.01);
    EXPECT_NEAR(double(a_poly[k].loop.size()) / double(a_sm[k].loop.size()), 1.0, 0.05);
    // copy_face_graph numbers the polyhedron's vertices in its own order: compare by position
    ASSERT_EQ(a_sm[k].input_map.size(), a_poly[k].input_map.size());
    std::vector<Point> poly_points;
    for (auto v : vertices(poly))
      poly_points.push_back(v->point());
    std::map<Point, std::size_t> poly_index;
    for (std::size_t j = 0; j < poly_points.size(); ++j)
      poly_index.emplace(poly_points[j], j);
    std::size_t same = 0;
    for (auto v : sm.vertices()) {
      const std::size_t j = poly_index.at(sm.point(v));
      const Point image_sm = sm.point(Mesh::Vertex_index(Mesh::size_type(a_sm[k].input_map[v.idx()])));
      same += image_sm == poly_points[a_poly[k].input_map[j]];
    }
    EXPECT_GT(double(same) / double(a_sm[k].input_map.size()), 0.99);
  }
  // the plane x = 0 is the first
  EXPECT_GT(std::abs(a_sm.front().plane->normal[0]), std::cos(CGAL_PI / 180.0));
}
