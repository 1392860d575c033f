// The whole method on a small generated pair (a few hundred vertices): the one pipeline suite
// that also runs in the sanitizer pass, so that AddressSanitizer and UBSan see every stage, from
// the work mesh to the dense map and the Blended Intrinsic Maps fallback.
#include "four_legged_shape.h"
#include "test_support.h"

#include <CGAL/find_surface_correspondence.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <cmath>

namespace {

using namespace symaxis_test;
namespace SAC = CGAL::Symmetry_axis_correspondence;
namespace PMP = CGAL::Polygon_mesh_processing;

// the four-legged shape with its front-back symmetry broken (its only plane is y -> -y) and a
// copy bent in that plane: vertex i of one is vertex i of the other
Point bent(const Point& p) { return Point(p.x(), p.y(), p.z() + 0.12 * p.x() * p.x()); }

} // namespace

// Work mesh, axes, alignment, features, blended conformal maps, the fallback and the map carried
// to the input: the map sends each vertex near its true image.
TEST(SmallPipeline, WorkMeshToDenseMap)
{
  Mesh a = four_legged_shape(3).mesh;
  for (auto v : a.vertices()) {
    const Point& p = a.point(v);
    a.point(v) = Point(p.x() + 0.12 * p.x() * p.x(), p.y(), p.z());
  }
  Mesh b = a;
  for (auto v : b.vertices())
    b.point(v) = bent(b.point(v));
  ASSERT_LT(a.number_of_vertices(), 1000u);
  const SAC::Surface_correspondence<Mesh> r =
    SAC::find_surface_correspondence(a, b, SAC::parameters::number_of_work_vertices(std::size_t(400)));
  ASSERT_EQ(r.map.size(), a.number_of_vertices());
  EXPECT_GE(r.alignment.work_vertex_pairs.size(), 3u);
  EXPECT_GT(r.confidence, 0.0);
  EXPECT_LE(r.confidence, 1.0);
  double mean = 0;
  for (auto v : a.vertices())
    mean += std::sqrt(CGAL::squared_distance(r.map.image_point(v.idx()), bent(a.point(v))));
  mean /= double(a.number_of_vertices()) * std::sqrt(PMP::area(b));
  std::cout << "  " << a.number_of_vertices() << " vertices, method " << SAC::to_string(r.method)
            << ", confidence " << r.confidence << ", mean error " << mean << " sqrt(area)\n";
  EXPECT_LT(mean, 0.05);
}
