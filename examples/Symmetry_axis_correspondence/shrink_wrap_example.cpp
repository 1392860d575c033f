// Wraps a surface of several components with holes into one closed genus-zero mesh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/wrap_genus_zero.h>

#include <cstdlib>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SAC = CGAL::Symmetry_axis_correspondence;

int main(int argc, char** argv)
{
  const std::string filename = (argc > 1) ? argv[1] : CGAL::data_file_path("meshes/blobby_3cc.off");
  const std::string output = (argc > 2) ? argv[2] : "blobby_3cc_wrap.off";

  Mesh input, wrap;
  SAC::Wrap_report report;
  try {
    // the classification says what makes the input unusable as a work mesh as it is
    const SAC::Input_report input_report = SAC::read_input(filename, input);
    const SAC::Mesh_classification& c = input_report.classification;
    std::cout << filename << ": " << c.number_of_faces << " triangles, " << c.number_of_components
              << " components, " << c.number_of_boundary_loops << " boundary loops, "
              << c.number_of_non_manifold_edges << " non-manifold edges" << std::endl;

    // the shrink-wrap only (Wrap_method::best also builds an alpha wrap and keeps the closer),
    // on a grid of 64 voxels along the longest side, remeshed to about 3,000 vertices
    report = SAC::wrap_genus_zero(input, wrap,
                                  SAC::parameters::wrap_method(SAC::Wrap_method::shrink_wrap,
                                  SAC::parameters::wrap_resolution(64,
                                  SAC::parameters::number_of_work_vertices(3000))));
  } catch (const SAC::Input_error& e) {
    std::cerr << "Invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  std::cout << "wrap: " << report.number_of_vertices << " vertices, genus " << report.genus << ", V - E + F = "
            << report.euler_characteristic << (report.self_intersecting ? ", self-intersecting" : "")
            << std::endl;
  // the fit: the one-sided Hausdorff distance from samples of the input to the wrap
  std::cout << "fit " << 100 * report.relative_distance() << "% of the diagonal (" << report.distance << "), "
            << report.seconds << " s" << std::endl;
  for (const SAC::Wrap_candidate& k : report.candidates)
    std::cout << "  candidate " << SAC::to_string(k.method) << ": " << k.number_of_vertices << " vertices, "
              << (k.valid ? "valid" : "invalid") << std::endl;

  if (!CGAL::IO::write_polygon_mesh(output, wrap, CGAL::parameters::stream_precision(17))) {
    std::cerr << "Cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << std::endl;
  return EXIT_SUCCESS;
}
