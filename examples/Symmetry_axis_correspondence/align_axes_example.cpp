// Aligns the symmetry axes of two surfaces: analyses each once, then the cyclic time warping.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/find_surface_correspondence.h> // align_symmetry_axes() on analyses

#include <cstdlib>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SAC = CGAL::Symmetry_axis_correspondence;

int main(int argc, char** argv)
{
  const std::string file_1 = (argc > 1) ? argv[1] : CGAL::data_file_path("meshes/camel.off");
  const std::string file_2 = (argc > 2) ? argv[2] : CGAL::data_file_path("meshes/cow.off");

  Mesh mesh_1, mesh_2;
  try {
    SAC::read_input(file_1, mesh_1);
    SAC::read_input(file_2, mesh_2);
  } catch (const SAC::Input_error& e) {
    std::cerr << "Invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  // work mesh, geodesics, symmetry axes and their descriptors (200 samples per axis), once per
  // surface: an analysis can be aligned with any number of others
  const auto np = SAC::parameters::number_of_work_vertices(5000, SAC::parameters::number_of_axis_samples(200));
  const SAC::Surface_analysis<Mesh> analysis_1(mesh_1, np), analysis_2(mesh_2, np);
  for (const SAC::Surface_analysis<Mesh>* s : {&analysis_1, &analysis_2}) {
    std::cout << (s == &analysis_1 ? file_1 : file_2) << ": " << s->axes().size()
              << (s->axes().size() == 1 ? " axis" : " axes");
    for (const auto& axis : s->axes())
      std::cout << ", " << SAC::to_string(axis.kind)
                << " of quality " << axis.quality;
    std::cout << std::endl;
    if (s->axes().empty()) {
      std::cerr << "No symmetry axis: nothing to align" << std::endl;
      return EXIT_FAILURE;
    }
  }

  // every pair of axes, both directions, every start point; the best score wins
  const SAC::Axis_alignment alignment =
    SAC::align_symmetry_axes(analysis_1, analysis_2, SAC::parameters::gap_cost(0.5));
  std::cout << "aligned axis " << alignment.axis_1 << " of the first surface with axis " << alignment.axis_2
            << " of the second, " << (alignment.reversed ? "backwards" : "forwards") << " from sample "
            << alignment.start << std::endl;
  std::cout << "cost " << alignment.cost << ", score " << alignment.score << ", "
            << alignment.sample_pairs.size() << " sample pairs, " << alignment.work_vertex_pairs.size()
            << " vertex pairs" << std::endl;

  // the same pairs as vertices of the input meshes
  const std::size_t n = alignment.vertex_pairs.size();
  for (std::size_t k = 0; k < n; k += n / 4 + 1) {
    const auto [v1, v2] = alignment.vertex_pairs[k];
    std::cout << "  pair " << k << ": input vertex " << v1 << " (" << mesh_1.point(Mesh::Vertex_index(Mesh::size_type(v1)))
              << ") -> " << v2 << " (" << mesh_2.point(Mesh::Vertex_index(Mesh::size_type(v2))) << ")" << std::endl;
  }
  return EXIT_SUCCESS;
}
