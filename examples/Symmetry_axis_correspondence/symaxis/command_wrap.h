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

// the --method names of the wrap methods
inline const std::vector<std::pair<std::string, CGAL::Symmetry_axis_correspondence::Wrap_method>>& wrap_methods()
{
  using CGAL::Symmetry_axis_correspondence::Wrap_method;
  static const std::vector<std::pair<std::string, Wrap_method>> names{
    {"best", Wrap_method::best}, {"shrink", Wrap_method::shrink_wrap}, {"alpha", Wrap_method::alpha_wrap}};
  return names;
}

inline std::string wrap_method_name(CGAL::Symmetry_axis_correspondence::Wrap_method m)
{
  for (const auto& [name, method] : wrap_methods())
    if (method == m)
      return name;
  return "";
}

/// The command line of `symaxis wrap`.
inline const Command_spec& wrap_spec()
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const SAC::Wrap_settings d;
  static const Command_spec spec{
    "wrap", "IN OUT", "genus-zero wrap of a polygon soup or any surface, written to OUT (.off, .ply or .obj)",
    {vertices_option(),
     {"method", "best|shrink|alpha", wrap_method_name(d.wrap_method),
      "shrink: shrink-wrap, alpha: CGAL's alpha wrap, best: both, the better fit kept"},
     {"resolution", "N", default_text(std::size_t(d.wrap_resolution)), "grid resolution of the shrink-wrap (8 to 1024)"}},
    2, 2, ""};
  return spec;
}

inline int run_wrap(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, wrap_spec());
  const std::string in_file = args.positional()[0], out_file = args.positional()[1];
  const SAC::Wrap_settings defaults;
  const std::size_t target = work_vertex_count(args);
  const long resolution = args.get_integer("resolution", long(defaults.wrap_resolution));
  if (resolution < 8 || resolution > 1024)
    throw Usage_error("--resolution must be between 8 and 1024");
  SAC::Wrap_method method = defaults.wrap_method;
  if (args.has("method")) {
    const std::string m = args.get("method", "");
    const auto& names = wrap_methods();
    auto it = std::find_if(names.begin(), names.end(), [&](const auto& n) { return n.first == m; });
    if (it == names.end())
      throw Usage_error("unknown --method '" + m + "' (best, shrink, alpha)");
    method = it->second;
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
  {
    if (std::filesystem::path(out_file).has_parent_path())
      create_output_directory(std::filesystem::path(out_file).parent_path());
    Output_file output(out_file);
    if (!CGAL::IO::write_polygon_mesh(output.temporary_path().string(), wrap, CGAL::parameters::stream_precision(17)))
      throw Output_error("cannot write " + out_file);
    output.commit();
  }

  const auto& c = report.classification;
  console() << in_file << ": " << c.number_of_faces << " triangles, " << c.number_of_components
            << " components, " << c.number_of_boundary_edges << " boundary edges, "
            << c.number_of_non_manifold_edges << " non-manifold edges\n";
  console() << format("wrap (%s): %zu vertices, %zu triangles, V-E+F = %ld, genus %d, closed manifold, "
              "no self-intersection\n",
              SAC::to_string(w.method), w.number_of_vertices, w.number_of_faces,
              w.euler_characteristic, w.genus);
  console() << format("fit: %.6g (%.3f%% of the bounding-box diagonal %.6g), one-sided Hausdorff distance "
              "from the input's surface samples to the wrap\n",
              w.distance, 100.0 * w.relative_distance(), w.bounding_box_diagonal);
  if (w.enclosed_fraction > 0)
    console() << format("      %.3f%% of the diagonal over the samples not sealed inside the input (%.2f%% "
                "of the samples are: faces the outside cannot reach)\n",
                100.0 * w.visible_distance / w.bounding_box_diagonal, 100.0 * w.enclosed_fraction);
  console() << "candidates:\n";
  for (const auto& k : w.candidates)
    console() << format("  %-11s %7zu vertices, V-E+F = %ld, genus %d, %s, fit %.3f%%, %.2f s\n",
                SAC::to_string(k.method), k.number_of_vertices, k.euler_characteristic, k.genus,
                k.valid ? "valid" : "invalid", 100.0 * k.distance / w.bounding_box_diagonal,
                k.seconds);
  console() << format("time: %.2f s\n", w.seconds);
  console() << "timings:\n";
  Timings timings = report.timings;
  timings.insert(timings.end(), w.timings.begin(), w.timings.end());
  print_timings(console(), timings, "");
  console() << "wrote " << out_file << "\n";
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_WRAP_H
