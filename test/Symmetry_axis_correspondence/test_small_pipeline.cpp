// The whole method on a small generated pair (a few hundred vertices): the one pipeline suite
// that also runs in the sanitizer pass, so that AddressSanitizer and UBSan see every stage, from
// the work mesh to the dense map, the Blended Intrinsic Maps fallback and the map's quality.
#include "four_legged_shape.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Map_quality.h>
#include <CGAL/Symmetry_axis_correspondence/Pair_plausibility.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis_io.h>
#include <CGAL/find_surface_correspondence.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

namespace {

using namespace symaxis_test;
namespace SAC = CGAL::Symmetry_axis_correspondence;
namespace PMP = CGAL::Polygon_mesh_processing;

// the four-legged shape with its front-back symmetry broken (its only plane is y -> -y) and a
// copy bent in that plane: vertex i of one is vertex i of the other
Point bent(const Point& p) { return Point(p.x(), p.y(), p.z() + 0.12 * p.x() * p.x()); }

// a and b of the pipeline tests: the four-legged shape bent in x, and a copy bent further
std::pair<Mesh, Mesh> bent_pair()
{
  Mesh a = four_legged_shape(3).mesh;
  for (auto v : a.vertices()) {
    const Point& p = a.point(v);
    a.point(v) = Point(p.x() + 0.12 * p.x() * p.x(), p.y(), p.z());
  }
  Mesh b = a;
  for (auto v : b.vertices())
    b.point(v) = bent(b.point(v));
  return {a, b};
}

} // namespace

// Work mesh, axes, alignment, features, blended conformal maps, the fallback and the map carried
// to the input: the map sends each vertex near its true image, and its quality, measured on the
// work meshes, says that it is good.
TEST(SmallPipeline, WorkMeshToDenseMap)
{
  const auto [a, b] = bent_pair();
  ASSERT_LT(a.number_of_vertices(), 1000u);
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(400));
  const SAC::Surface_analysis<Mesh> sa(a, np), sb(b, np);
  const SAC::Surface_correspondence<Mesh> r = SAC::find_surface_correspondence(sa, sb, np);
  ASSERT_EQ(r.map.size(), a.number_of_vertices());
  // the same map between the work meshes
  ASSERT_TRUE(r.work_map.has_value());
  EXPECT_EQ(&r.work_map->source_mesh(), &sa.work_mesh().mesh());
  EXPECT_EQ(&r.work_map->target_mesh(), &sb.work_mesh().mesh());
  ASSERT_EQ(r.work_map->size(), sa.work_mesh().mesh().number_of_vertices());
  const SAC::Map_quality_evaluator<Mesh> evaluator(sa.conformal_surface().solver(),
                                                   sa.conformal_surface().features().samples,
                                                   sb.conformal_surface().solver());
  SAC::Map_quality q = evaluator.evaluate(*r.work_map);
  const SAC::Pair_plausibility pair = SAC::measure_pair_plausibility(sa.work_mesh(), sa.conformal_surface(),
                                                                     sb.work_mesh(), sb.conformal_surface());
  SAC::judge_pair_plausibility(pair, q);
  std::cout << "  quality: score " << q.score << ", distortion " << q.distortion << ", coverage " << q.coverage
            << ", flipped " << q.flipped_fraction << ", shape distance " << pair.shape_distance << ", "
            << SAC::map_verdict_name(q.verdict) << (q.reasons.empty() ? "" : ": " + q.reasons.front()) << "\n";
  EXPECT_EQ(q.verdict, SAC::Map_verdict::good);
  EXPECT_LT(pair.shape_distance, 0.03); // a bent copy: nearly isometric
  // the overload on the input meshes keeps no map to work meshes that end with the call
  EXPECT_FALSE(SAC::find_surface_correspondence(a, b, np).work_map.has_value());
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

namespace {

std::string saved(const SAC::Surface_analysis<Mesh>& s, std::uint64_t source = 0)
{
  std::ostringstream out(std::ios::binary);
  SAC::write_surface_analysis(out, s, source);
  return out.str();
}

template <class NP>
std::unique_ptr<SAC::Surface_analysis<Mesh>> loaded(const std::string& bytes, const Mesh& input, const NP& np,
                                                    std::optional<std::uint64_t> source = std::nullopt)
{
  std::istringstream in(bytes, std::ios::binary);
  return SAC::read_surface_analysis(in, input, np, source);
}

} // namespace

// An analysis saved and loaded gives the map of the analysis it was saved from, bit for bit, and
// saves to the same bytes again.
TEST(SmallPipeline, SavedAnalysisGivesTheSameMap)
{
  const auto [a, b] = bent_pair();
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(400));
  const SAC::Surface_analysis<Mesh> sa(a, np), sb(b, np);
  const std::string bytes_a = saved(sa, 7), bytes_b = saved(sb);
  const auto la = loaded(bytes_a, a, np, std::uint64_t(7)), lb = loaded(bytes_b, b, np);
  EXPECT_EQ(saved(*la, 7), bytes_a);
  EXPECT_EQ(la->axes().size(), sa.axes().size());
  EXPECT_EQ(la->conformal_surface().feature_points(), sa.conformal_surface().feature_points());
  // the solver from its saved factors and the flattening from its saved harmonic function
  const auto& ca = sa.conformal_surface();
  const auto& cl = la->conformal_surface();
  EXPECT_EQ(cl.solver().distances_from_many_indices({0, 17, 250}), ca.solver().distances_from_many_indices({0, 17, 250}));
  ASSERT_EQ(cl.flattening().number_of_vertices(), ca.flattening().number_of_vertices());
  for (std::size_t i = 0; i < ca.flattening().number_of_vertices(); ++i)
    ASSERT_EQ(cl.flattening().vertex_image(i), ca.flattening().vertex_image(i)) << "vertex " << i;
  const SAC::Surface_correspondence<Mesh> r = SAC::find_surface_correspondence(sa, sb, np);
  const SAC::Surface_correspondence<Mesh> s = SAC::find_surface_correspondence(*la, *lb, np);
  ASSERT_EQ(r.map.size(), s.map.size());
  EXPECT_EQ(r.method, s.method);
  EXPECT_EQ(r.confidence, s.confidence);
  std::size_t different = 0;
  for (std::size_t i = 0; i < r.map.size(); ++i)
    different += r.map.image(i).first != s.map.image(i).first || r.map.image(i).second != s.map.image(i).second;
  EXPECT_EQ(different, 0u) << "images differ between the analysis and its saved copy";
}

// A stream that cannot seek, as a pipe: the reader reads it whole first.
class Unseekable_buffer : public std::stringbuf
{
public:
  explicit Unseekable_buffer(const std::string& s) : std::stringbuf(s, std::ios::in | std::ios::binary) {}

protected:
  pos_type seekoff(off_type, std::ios::seekdir, std::ios::openmode) override { return pos_type(off_type(-1)); }
  pos_type seekpos(pos_type, std::ios::openmode) override { return pos_type(off_type(-1)); }
};

TEST(SmallPipeline, SavedAnalysisReadsFromAStreamThatCannotSeek)
{
  const Mesh a = bent_pair().first;
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(400));
  const SAC::Surface_analysis<Mesh> sa(a, np);
  const std::string bytes = saved(sa, 7);
  Unseekable_buffer whole(bytes), cut(bytes.substr(0, bytes.size() - 100));
  std::istream in(&whole), in_cut(&cut);
  EXPECT_EQ(saved(*SAC::read_surface_analysis(in, a, np, std::uint64_t(7)), 7), bytes);
  try {
    SAC::read_surface_analysis(in_cut, a, np);
    ADD_FAILURE() << "a truncated file loaded";
  } catch (const SAC::Analysis_file_error& e) {
    EXPECT_EQ(e.problem(), SAC::Analysis_file_problem::truncated);
  }
}

// The hash of the file: the same whatever pieces the bytes come in, changed by any changed bit,
// any added zero byte and any other seed.
TEST(SmallPipeline, SavedAnalysisHash)
{
  std::string bytes(1000, '\0');
  std::uint64_t x = 88172645463325252ull;
  for (char& c : bytes) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    c = char(x);
  }
  const std::uint64_t whole = SAC::analysis_source_hash(bytes.data(), bytes.size());
  for (std::size_t step : {1, 3, 8, 31, 32, 33, 100, 999}) {
    SAC::internal::Word_hash h;
    for (std::size_t i = 0; i < bytes.size(); i += step)
      h.update(bytes.data() + i, std::min(step, bytes.size() - i));
    EXPECT_EQ(h.digest(), whole) << "pieces of " << step;
  }
  // a hash continued from another depends on it (the Python module hashes points, then faces)
  EXPECT_NE(SAC::analysis_source_hash(bytes.data() + 600, 400, SAC::analysis_source_hash(bytes.data(), 600)),
            SAC::analysis_source_hash(bytes.data() + 600, 400, SAC::analysis_source_hash(bytes.data() + 1, 600)));
  EXPECT_NE(SAC::analysis_source_hash(bytes.data(), bytes.size(), 1), whole);
  for (std::size_t n : {0, 1, 7, 8, 9, 31, 32, 33})
    EXPECT_NE(SAC::analysis_source_hash(std::string(n + 1, '\0').data(), n + 1),
              SAC::analysis_source_hash(std::string(n, '\0').data(), n)) << n << " zero bytes";
  std::size_t unchanged = 0;
  for (std::size_t bit = 0; bit < 8 * bytes.size(); ++bit) {
    std::string flipped = bytes;
    flipped[bit / 8] = char(flipped[bit / 8] ^ (1 << (bit % 8)));
    unchanged += SAC::analysis_source_hash(flipped.data(), flipped.size()) == whole;
  }
  EXPECT_EQ(unchanged, 0u);
}

// A saved analysis that is not one, of another version, cut short, with a changed byte, made
// with other settings or from another input is refused with the problem named.
TEST(SmallPipeline, DamagedSavedAnalysisIsRefused)
{
  const auto [a, b] = bent_pair();
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(400));
  const SAC::Surface_analysis<Mesh> sa(a, np);
  const std::string bytes = saved(sa, 7);
  auto problem = [&](const std::string& file, const Mesh& input, auto np_asked,
                     std::optional<std::uint64_t> source = std::nullopt) {
    try {
      loaded(file, input, np_asked, source);
    } catch (const SAC::Analysis_file_error& e) {
      return std::string(SAC::to_string(e.problem()));
    }
    return std::string("loaded");
  };
  EXPECT_EQ(problem(bytes, a, np), "loaded");
  EXPECT_EQ(problem("OFF\n3 1 0\n", a, np), "not_an_analysis");
  std::string version = bytes;
  version[16] = char(9);
  EXPECT_EQ(problem(version, a, np), "other_version");
  EXPECT_EQ(problem(bytes.substr(0, bytes.size() - 10), a, np), "truncated");
  EXPECT_EQ(problem(bytes.substr(0, 20), a, np), "not_an_analysis");
  for (std::size_t at : {std::size_t(60), bytes.size() / 2, bytes.size() - 1}) {
    std::string flipped = bytes;
    flipped[at] = char(flipped[at] ^ 0x10);
    EXPECT_EQ(problem(flipped, a, np), "corrupted") << "byte " << at;
  }
  EXPECT_EQ(problem(bytes + "x", a, np), "corrupted");
  EXPECT_EQ(problem(bytes, a, SAC::parameters::number_of_work_vertices(std::size_t(300))), "other_parameters");
  EXPECT_EQ(problem(bytes, b, np), "other_input");
  EXPECT_EQ(problem(bytes, a, np, std::uint64_t(8)), "other_input");
}
