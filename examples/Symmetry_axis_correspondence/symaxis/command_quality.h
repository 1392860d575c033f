// symaxis quality A B MAP [--reverse-map FILE]: the quality and verdict of a map made by any
// program (map.txt, BIM's .map, a list of target vertices), without ground truth.
#ifndef SYMAXIS_COMMAND_QUALITY_H
#define SYMAXIS_COMMAND_QUALITY_H

#include "common.h"
#include "file_vertices.h"
#include "map_quality_output.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/Map_quality.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/Symmetry_axis_correspondence/run_both.h>

#include <CGAL/Real_timer.h>

#include <filesystem>
#include <optional>

namespace symaxis {


/// The command line of `symaxis quality`.
inline const Command_spec& quality_spec()
{
  static const Command_spec spec = [] {
    Command_spec s{
      "quality", "A B MAP", "quality and verdict of a map from A to B without ground truth (any program's map)",
      {out_option("A_to_B_quality"),
       {"reverse-map", "FILE", "", "a map from B to A: also the consistency of the two maps"},
       vertices_option(), wrap_option(), strict_option()},
      3, 3,
      "MAP has one line per file vertex of A: a target vertex id (BIM's .map, a vertex list) or the\n"
      "line of symaxis map's map.txt. The map is measured on the work meshes of A and B, as symaxis map\n"
      "measures its own. Writes in the output folder quality.json, vertex_quality.txt (per file vertex\n"
      "of A, 1 reliable, 0 not) and quality.ply"};
    for (const Option& o : picture_options(true))
      s.options.push_back(o);
    return s;
  }();
  return spec;
}

inline int run_quality(const std::vector<std::string>& argv)
{
  const Arguments args(argv, quality_spec());
  Pictures pictures(args);
  const std::string file_a = args.positional()[0], file_b = args.positional()[1], map_file = args.positional()[2];
  const std::size_t target = work_vertex_count(args);
  const auto np = SAC::parameters::number_of_work_vertices(target, SAC::parameters::wrap_mode(wrap_mode(args)));
  const std::filesystem::path out_dir = output_directory(args, default_folder(file_a, file_b) + "_quality");

  Timings timings;
  CGAL::Real_timer timer;
  timer.start();
  Mesh mesh_a, mesh_b;
  const auto reports = read_two_inputs(file_a, mesh_a, file_b, mesh_b);
  const SAC::Surface_map<Mesh> map = read_map_file(map_file, mesh_a, mesh_b, reports.first, reports.second);
  std::optional<SAC::Surface_map<Mesh>> reverse;
  if (args.has("reverse-map"))
    reverse.emplace(read_map_file(args.get("reverse-map", ""), mesh_b, mesh_a, reports.second, reports.first));
  timings.emplace_back("read", timer.time());
  timer.reset();
  std::optional<SAC::Work_mesh<Mesh>> work_a, work_b;
  naming_file(file_a + " -> " + file_b, [&] {
    SAC::run_both([&] { work_a.emplace(mesh_a, np); }, [&] { work_b.emplace(mesh_b, np); });
    return 0;
  });
  timings.emplace_back("work meshes", timer.time());
  timer.reset();
  std::optional<SAC::Conformal_surface<Mesh>> surface_a, surface_b;
  SAC::run_both([&] { surface_a.emplace(work_a->mesh(), np); }, [&] { surface_b.emplace(work_b->mesh(), np); });
  timings.emplace_back("geodesics and flattening", timer.time());
  timer.reset();
  const SAC::Surface_map<Mesh> work_map = SAC::work_mesh_map(map, *work_a, *work_b);
  std::optional<SAC::Surface_map<Mesh>> work_reverse;
  if (reverse)
    work_reverse.emplace(SAC::work_mesh_map(*reverse, *work_b, *work_a));
  const Map_quality_report quality = work_map_quality(*work_a, *surface_a, *work_b, *surface_b, work_map,
                                                      work_reverse ? &*work_reverse : nullptr, std::nullopt);
  timings.emplace_back("quality", timer.time());
  timer.reset();

  create_output_directory(out_dir);
  write_quality_files(out_dir, quality, reports.first, mesh_a, std::filesystem::path(file_a).filename().string(),
                      pictures);
  timings.emplace_back("write", timer.time());
  write_output_file(out_dir / "quality.json", [&](std::ostream& js) {
    js << "{\n  \"format_version\": " << json_format_version << ",\n  \"source\": " << json_string(file_a)
       << ",\n  \"target\": " << json_string(file_b) << ",\n  \"map\": " << json_string(map_file)
       << ",\n  \"reverse_map\": "
       << (args.has("reverse-map") ? json_string(args.get("reverse-map", "")) : std::string("null"))
       << ",\n  \"source_vertices\": " << reports.first.input_points.size()
       << ",\n  \"target_vertices\": " << reports.second.input_points.size() << ",\n  \"work_vertices\": ["
       << num_vertices(work_a->mesh()) << ", " << num_vertices(work_b->mesh()) << "],\n  \"quality\": "
       << quality_json(quality) << ",\n";
    write_timings_json(js, timings);
    js << "\n}\n";
  });
  print_verdict(quality.quality);
  console() << file_a << " -> " << file_b << ", map " << map_file << "\n";
  print_pair_timings(console(), timings);
  console() << "wrote in " << out_dir.string() << ": quality.json vertex_quality.txt quality.ply\n";
  pictures.draw();
  return args.has("strict") && quality.quality.verdict == SAC::Map_verdict::failed ? exit_failed_verdict : exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_QUALITY_H
