// read_surface_map() on any bytes, for a fixed pair of meshes read from files: the source has
// a point merged into another and a point no face uses (so that file ids and mesh ids differ),
// the target is a cube. The map must be read or rejected with Input_error; a map read must have
// one valid image per source vertex.
#include "fuzz_support.h"

#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>

#include <sstream>

namespace {

using namespace symaxis_fuzz;

struct Pair
{
  Mesh source, target;
  SAC::Input_report source_report, target_report;
};

const Pair& meshes()
{
  static const Pair pair = [] {
    Pair p;
    // an octahedron whose last face repeats point 1 as point 6, plus an unused point 7
    const std::string source = "OFF\n8 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n-1 0 0\n5 5 5\n"
                               "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 6 2 5\n3 3 1 5\n3 0 3 5\n";
    const std::string target = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                               "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
    require(read(reinterpret_cast<const std::uint8_t*>(source.data()), source.size(), "off", p.source,
                 &p.source_report), "the source reads");
    require(read(reinterpret_cast<const std::uint8_t*>(target.data()), target.size(), "off", p.target,
                 &p.target_report), "the target reads");
    return p;
  }();
  return pair;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const Pair& p = meshes();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const SAC::Surface_map<Mesh> map =
      SAC::read_surface_map(in, p.source, p.target, p.source_report.input_vertex_to_mesh_vertex,
                            p.target_report.input_vertex_to_mesh_vertex, "fuzz.map");
    require(map.size() == num_vertices(p.source), "one image per source vertex");
    for (std::size_t i = 0; i < map.size(); ++i) {
      require(std::size_t(map.image(i).first) < num_faces(p.target), "a target face");
      require(map.nearest_target_vertex(i) < num_vertices(p.target), "a target vertex");
      (void)map.image_point(i);
    }
    std::ostringstream out;
    map.write(out);
  } catch (const SAC::Input_error&) {
  }
  return 0;
}
