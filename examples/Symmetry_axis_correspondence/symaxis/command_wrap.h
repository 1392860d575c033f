// symaxis wrap IN OUT: the genus-zero wrap of a surface or polygon soup, written to OUT.
#ifndef SYMAXIS_COMMAND_WRAP_H
#define SYMAXIS_COMMAND_WRAP_H

#include "command_info.h"
#include "common.h"

#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/wrap_genus_zero.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace symaxis {

inline int run_wrap(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, {}, {"vertices", "method", "resolution"});
  if (args.positional().size() != 2)
    throw Usage_error("usage: symaxis wrap IN OUT [--vertices N] [--method best|shrink|alpha] "
                      "[--resolution N] [--threads N]");
  const std::string in_file = args.positional()[0], out_file = args.positional()[1];
  const SAC::Wrap_settings defaults;
  const std::size_t target = work_vertex_count(args);
  const long resolution = args.get_integer("resolution", long(defaults.wrap_resolution));
  if (resolution < 8 || resolution > 1024)
    throw Usage_error("--resolution must be between 8 and 1024");
  SAC::Wrap_method method = defaults.wrap_method;
  if (args.has("method")) {
    const std::string m = args.get("method", "");
    if (m == "best")
      method = SAC::Wrap_method::best;
    else if (m == "shrink")
      method = SAC::Wrap_method::shrink_wrap;
    else if (m == "alpha")
      method = SAC::Wrap_method::alpha_wrap;
    else
      throw Usage_error("unknown --method '" + m + "' (best, shrink, alpha)");
  }
  std::string ext = std::filesystem::path(out_file).extension().string();
  for (char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".off" && ext != ".ply" && ext != ".obj")
    throw Usage_error("the output " + out_file + " must end in .off, .ply or .obj");

  Mesh input, wrap;
  const SAC::Input_report report = SAC::read_input(in_file, input);
  const SAC::Wrap_report w = SAC::wrap_genus_zero(
    input, wrap,
    SAC::parameters::wrap_method(method,
      SAC::parameters::wrap_resolution(int(resolution),
        SAC::parameters::number_of_work_vertices(target))));
  if (!CGAL::IO::write_polygon_mesh(out_file, wrap, CGAL::parameters::stream_precision(17)))
    throw SAC::Input_error(out_file, SAC::Input_problem::unreadable_file, "cannot write the wrap");

  const auto& c = report.classification;
  std::cout << in_file << ": " << c.number_of_faces << " triangles, " << c.number_of_components
            << " components, " << c.number_of_boundary_edges << " boundary edges, "
            << c.number_of_non_manifold_edges << " non-manifold edges\n";
  std::printf("wrap (%s): %zu vertices, %zu triangles, V-E+F = %ld, genus %d, closed manifold, "
              "no self-intersection\n",
              SAC::to_string(w.method), w.number_of_vertices, w.number_of_faces,
              w.euler_characteristic, w.genus);
  std::printf("fit: %.6g (%.3f%% of the bounding-box diagonal %.6g), one-sided Hausdorff distance "
              "from the input's surface samples to the wrap\n",
              w.distance, 100.0 * w.relative_distance(), w.bounding_box_diagonal);
  if (w.enclosed_fraction > 0)
    std::printf("      %.3f%% of the diagonal over the samples not sealed inside the input (%.2f%% "
                "of the samples are: faces the outside cannot reach)\n",
                100.0 * w.visible_distance / w.bounding_box_diagonal, 100.0 * w.enclosed_fraction);
  std::cout << "candidates:\n";
  for (const auto& k : w.candidates)
    std::printf("  %-11s %7zu vertices, V-E+F = %ld, genus %d, %s, fit %.3f%%, %.2f s\n",
                SAC::to_string(k.method), k.number_of_vertices, k.euler_characteristic, k.genus,
                k.valid ? "valid" : "invalid", 100.0 * k.distance / w.bounding_box_diagonal,
                k.seconds);
  std::printf("time: %.2f s\n", w.seconds);
  std::fflush(stdout);
  std::cout << "timings:\n";
  print_timings(std::cout, report.timings, "");
  print_timings(std::cout, w.timings, "");
  std::cout << "wrote " << out_file << "\n";
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_WRAP_H
