// Computes a dense map between two surfaces (the whole method) and writes it as text.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/find_surface_correspondence.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SAC = CGAL::Symmetry_axis_correspondence;

int main(int argc, char** argv)
{
  const std::string source_file = (argc > 1) ? argv[1] : CGAL::data_file_path("meshes/camel.off");
  const std::string target_file = (argc > 2) ? argv[2] : CGAL::data_file_path("meshes/cow.off");
  const std::string output = (argc > 3) ? argv[3] : "camel_to_cow.map.txt";

  Mesh source, target;
  try {
    SAC::read_input(source_file, source);
    SAC::read_input(target_file, target);
    std::cout << source_file << ": " << num_vertices(source) << " vertices, " << target_file << ": "
              << num_vertices(target) << " vertices" << std::endl;

    // both surfaces analysed on work meshes of about 5,000 vertices; the symmetry-axis map is
    // compared with the pair's Blended Intrinsic Maps and the more confident one is kept
    const SAC::Surface_correspondence<Mesh> result = SAC::find_surface_correspondence(
      source, target,
      SAC::parameters::number_of_work_vertices(5000, SAC::parameters::blended_intrinsic_map_fallback(true)));

    const bool axes = result.method == SAC::Correspondence_method::symmetry_axes;
    std::cout << "method: " << (axes ? "symmetry axes" : "blended intrinsic maps") << ", confidence "
              << result.confidence << " (symmetry axes " << result.symmetry_axis_confidence
              << ", blended intrinsic maps " << result.blended_intrinsic_map_confidence << ")" << std::endl;
    std::cout << result.alignment.work_vertex_pairs.size() << " axis correspondences, "
              << result.feature_pairs.size() << " feature correspondences, "
              << result.number_of_triplets << " triplets" << std::endl;

    // the image of a source vertex is a point in a target face
    const SAC::Surface_map<Mesh>& map = result.map;
    std::cout << "source vertex 0 " << source.point(map.source_vertex(0)) << " -> " << map.image_point(0)
              << " (nearest target vertex " << map.nearest_target_vertex(0) << ")" << std::endl;

    // one line per source vertex: target_vertex face w0 w1 w2
    std::ofstream out(output);
    map.write(out);
    if (!out) {
      std::cerr << "Cannot write " << output << std::endl;
      return EXIT_FAILURE;
    }
    std::cout << "wrote the map of " << map.size() << " vertices to " << output << std::endl;
  } catch (const SAC::Input_error& e) {
    std::cerr << "Invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  } catch (const SAC::No_symmetry_error& e) {
    std::cerr << "No symmetry axis: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
