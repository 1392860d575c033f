// Carries vertex colours from one surface to another through a dense map.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/find_surface_correspondence.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Color = CGAL::IO::Color;
namespace SAC = CGAL::Symmetry_axis_correspondence;

int main(int argc, char** argv)
{
  const std::string source_file = (argc > 1) ? argv[1] : CGAL::data_file_path("meshes/camel.off");
  const std::string target_file = (argc > 2) ? argv[2] : CGAL::data_file_path("meshes/cow.off");

  Mesh source, target;
  try {
    SAC::read_input(source_file, source);
    SAC::read_input(target_file, target);
    const SAC::Surface_correspondence<Mesh> result = SAC::find_surface_correspondence(
      source, target, SAC::parameters::number_of_work_vertices(5000));
    const SAC::Surface_map<Mesh>& map = result.map;
    std::cout << "map of confidence " << result.confidence << std::endl;

    // colour the source by position: red, green and blue along x, y and z of its bounding box
    auto source_colors = source.add_property_map<Mesh::Vertex_index, Color>("v:color").first;
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(source);
    auto channel = [&](const Point& p, int i) {
      return static_cast<unsigned char>(255 * (p[i] - box.min(i)) / (box.max(i) - box.min(i)));
    };
    for (Mesh::Vertex_index v : vertices(source))
      put(source_colors, v, Color(channel(source.point(v), 0), channel(source.point(v), 1), channel(source.point(v), 2)));

    // the map works on values by vertex index: read them from the source's property map, push
    // them forward (each target vertex takes the colour of the source vertex whose image is
    // nearest) and store them in a property map of the target
    std::vector<Color> values(map.size());
    for (std::size_t i = 0; i < map.size(); ++i)
      values[i] = get(source_colors, map.source_vertex(i));
    const std::vector<Color> carried = map.push_forward(values);
    auto target_colors = target.add_property_map<Mesh::Vertex_index, Color>("v:color").first;
    for (std::size_t j = 0; j < carried.size(); ++j)
      put(target_colors, map.target_vertex(j), carried[j]);
    std::cout << carried.size() << " target vertices coloured" << std::endl;

    // both meshes with their colours, as ASCII PLY files named after the inputs
    auto write = [](const std::string& file, const Mesh& mesh, Mesh::Property_map<Mesh::Vertex_index, Color> colors) {
      const std::string name = std::filesystem::path(file).stem().string() + ".colored.ply";
      const bool ok = CGAL::IO::write_polygon_mesh(
        name, mesh, CGAL::parameters::vertex_color_map(colors).use_binary_mode(false));
      (ok ? std::cout : std::cerr) << (ok ? "wrote " : "Cannot write ") << name << std::endl;
      return ok;
    };
    if (!write(source_file, source, source_colors) || !write(target_file, target, target_colors))
      return EXIT_FAILURE;
  } catch (const SAC::Input_error& e) {
    std::cerr << "Invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  } catch (const SAC::No_symmetry_error& e) {
    std::cerr << "No symmetry axis: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
