// Extracts the reflective symmetry axes of a surface and writes the best one as a polyline.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SAC = CGAL::Symmetry_axis_correspondence;

int main(int argc, char** argv)
{
  const std::string filename = (argc > 1) ? argv[1] : CGAL::data_file_path("meshes/cow.off");
  const std::string output = (argc > 2) ? argv[2] : "axis.polylines.txt";

  Mesh mesh;
  std::vector<SAC::Symmetry_axis<Point>> axes;
  try {
    SAC::read_input(filename, mesh); // validates and repairs; throws SAC::Input_error
    std::cout << filename << ": " << num_vertices(mesh) << " vertices" << std::endl;

    // extrinsic symmetry planes first; intrinsic self-maps only if no plane is accepted
    SAC::extract_symmetry_axes(mesh, std::back_inserter(axes),
                               SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::automatic,
                               SAC::parameters::symmetry_threshold(0.012)));
  } catch (const SAC::Input_error& e) {
    std::cerr << "Invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  if (axes.empty()) {
    std::cerr << "No reflective symmetry found on " << filename << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << axes.size() << (axes.size() == 1 ? " axis" : " axes") << " found (best first):" << std::endl;
  for (const SAC::Symmetry_axis<Point>& axis : axes) {
    std::cout << "  " << SAC::to_string(axis.kind)
              << " axis: quality " << axis.quality << ", length " << axis.length << ", "
              << axis.loop.size() << " loop vertices";
    if (axis.plane) // extrinsic axes lie in their symmetry plane
      std::cout << ", plane normal (" << axis.plane->normal[0] << ", " << axis.plane->normal[1] << ", "
                << axis.plane->normal[2] << "), delta " << axis.plane->delta;
    std::cout << std::endl;
  }

  // the best axis in CGAL's polylines format: a closed curve, its first point repeated
  const std::vector<Point>& curve = axes.front().polyline;
  std::ofstream out(output);
  out.precision(17);
  out << curve.size() + 1;
  for (std::size_t i = 0; i <= curve.size(); ++i)
    out << " " << curve[i % curve.size()];
  out << std::endl;
  if (!out) {
    std::cerr << "Cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote the best axis (" << curve.size() << " points) to " << output << std::endl;
  return EXIT_SUCCESS;
}
