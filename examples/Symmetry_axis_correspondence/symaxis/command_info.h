// symaxis info MESH: the input report, the work mesh and the time of each step.
#ifndef SYMAXIS_COMMAND_INFO_H
#define SYMAXIS_COMMAND_INFO_H

#include "common.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <iomanip>
#include <iostream>

namespace symaxis {

inline void print_input_report(std::ostream& out,
                               const CGAL::Symmetry_axis_correspondence::Input_report& r)
{
  const auto& c = r.classification;
  out << "input: " << r.file << " (" << r.format << ")\n"
      << "  file:        " << r.number_of_input_points << " points, " << r.number_of_input_polygons
      << " polygons\n"
      << "  repairs:     " << r.number_of_polygons_triangulated << " polygons triangulated, "
      << r.number_of_merged_points << " duplicate points merged, "
      << r.number_of_degenerate_faces_removed << " degenerate faces dropped, "
      << r.number_of_duplicate_faces_removed << " duplicate faces dropped\n"
      << "  surface:     " << c.number_of_vertices << " vertices, " << c.number_of_edges
      << " edges, " << c.number_of_faces << " triangles, area " << std::setprecision(6) << r.area
      << "\n"
      << "  topology:    " << (c.is_closed() ? "closed" : "open") << ", "
      << (c.is_connected() ? "connected" : "not connected") << ", "
      << (c.is_manifold() ? "manifold" : "non-manifold") << ", V-E+F = "
      << c.euler_characteristic << ", genus "
      << (c.genus >= 0 ? std::to_string(c.genus) : std::string("undefined")) << "\n"
      << "  components:  " << c.number_of_components << "\n"
      << "  boundary:    " << c.number_of_boundary_edges << " edges in "
      << c.number_of_boundary_loops << " loops\n"
      << "  non-manifold: " << c.number_of_non_manifold_edges << " edges, "
      << c.number_of_non_manifold_vertices << " vertices\n";
  if (r.number_of_points_duplicated > 0) {
    const auto& m = r.mesh_classification;
    out << "  mesh:        " << r.number_of_points_duplicated
        << " non-manifold vertices split: " << (m.is_closed() ? "closed" : "open") << ", "
        << (m.is_manifold() ? "manifold" : "non-manifold") << ", V-E+F = "
        << m.euler_characteristic << ", genus "
        << (m.genus >= 0 ? std::to_string(m.genus) : std::string("undefined")) << "\n";
  }
  if (c.number_of_isolated_vertices > 0)
    out << "  unused:      " << c.number_of_isolated_vertices << " points used by no face\n";
}

/// The command line of `symaxis info`.
inline const Command_spec& info_spec()
{
  static const Command_spec spec{"info", "MESH", "report on the input and its work mesh, with the time of each step",
                                 {vertices_option(), wrap_option()}, 1, 1, ""};
  return spec;
}

inline int run_info(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, info_spec());
  const std::size_t target = work_vertex_count(args);
  const SAC::Wrap_mode wrap = wrap_mode(args);

  Mesh input;
  const SAC::Input_report report = SAC::read_input(args.positional()[0], input);
  print_input_report(console(), report);

  console() << "work mesh: ";
  try {
    const SAC::Work_mesh<Mesh> work(
      input, SAC::parameters::number_of_work_vertices(target, SAC::parameters::wrap_mode(wrap)));
    console() << num_vertices(work.mesh()) << " vertices, " << num_faces(work.mesh())
              << " triangles ("
              << (work.is_wrapped() ? "genus-zero wrap (" + std::string(SAC::to_string(work.wrap_report().method)) +
                                        "), fit " + std::to_string(100.0 * work.wrap_report().relative_distance()) +
                                        "% of the diagonal, deviation " + std::to_string(work.deviation())
                  : work.is_remeshed() ? "isotropically remeshed, edge length " +
                                         std::to_string(work.target_edge_length()) +
                                         ", deviation " + std::to_string(work.deviation())
                                     : std::string("the input, untouched"));
    if (work.number_of_holes_filled() > 0)
      console() << "; " << work.number_of_holes_filled() << " holes filled, "
                << std::setprecision(3) << 100.0 * work.filled_area() / work.input_area()
                << "% of the area";
    console() << ")\n";
    Timings timings = report.timings;
    for (const auto& t : work.timings())
      timings.emplace_back("work mesh: " + t.first, t.second);
    console() << "timings:\n";
    print_timings(console(), timings, "");
    return exit_ok;
  } catch (const SAC::Input_error& e) {
    if (e.problem() != SAC::Input_problem::unsupported_surface)
      throw;
    console() << "needs the genus-zero shrink-wrap (" << e.what() << ")\n";
  }
  console() << "timings:\n";
  print_timings(console(), report.timings, "");
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_INFO_H
