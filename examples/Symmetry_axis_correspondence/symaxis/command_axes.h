// symaxis axes MESH [--out DIR] [--kind auto|extrinsic|intrinsic]: the reflective symmetries of a
// surface (planes, or intrinsic self-maps when no plane is accepted) and their axis curves.
#ifndef SYMAXIS_COMMAND_AXES_H
#define SYMAXIS_COMMAND_AXES_H

#include "command_info.h"
#include "common.h"
#include "file_vertices.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Real_timer.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

namespace symaxis {

/// --kind auto|extrinsic|intrinsic, shared by axes and eval-symmetry.
inline Option symmetry_kind_option()
{
  return {"kind", "auto|extrinsic|intrinsic", "auto",
          "the kind of symmetry: planes (extrinsic), intrinsic self-maps, or auto: intrinsic when no\n"
          "plane is accepted"};
}

/// The value of --kind.
inline CGAL::Symmetry_axis_correspondence::Symmetry_kind_selection symmetry_kind(const Arguments& args)
{
  using CGAL::Symmetry_axis_correspondence::Symmetry_kind_selection;
  const std::string name = args.get("kind", "auto");
  if (name == "extrinsic")
    return Symmetry_kind_selection::extrinsic;
  if (name == "intrinsic")
    return Symmetry_kind_selection::intrinsic;
  if (name != "auto")
    throw Usage_error("--kind expects auto, extrinsic or intrinsic, got '" + name + "'");
  return Symmetry_kind_selection::automatic;
}

/// --threshold T, shared by axes and align.
inline Option symmetry_threshold_option()
{
  return {"threshold", "T",
          default_text(CGAL::Symmetry_axis_correspondence::Symmetry_axes_settings().symmetry_threshold),
          "largest mean reflection distance / sqrt(area) of an accepted symmetry plane"};
}

/// The command line of `symaxis axes`.
inline const Command_spec& axes_spec()
{
  static const Command_spec spec = [] {
    Command_spec s{"axes", "MESH", "reflective symmetry planes (or intrinsic self-maps) and their axis curves",
                   {out_option("NAME"), vertices_option(), wrap_option(), binary_option(), symmetry_threshold_option(),
                    symmetry_kind_option()},
                   1, 1,
                   "writes axes.json, symmetry_map.txt, axes.polylines.txt and NAME.symmetry.ply in the output folder;\n"
                   "exit code 3 when the surface has no reflective symmetry"};
    for (const Option& o : picture_options(true))
      s.options.push_back(o);
    return s;
  }();
  return spec;
}

inline int run_axes(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, axes_spec());
  Pictures pictures(args); // checks --size, --view and --up before the long steps
  const SAC::Symmetry_kind_selection kind = symmetry_kind(args);
  const std::string file = args.positional()[0];
  const std::size_t target = work_vertex_count(args);
  const double threshold = positive_option(args, "threshold", SAC::Symmetry_axes_settings().symmetry_threshold);
  const std::filesystem::path out_dir = output_directory(args, default_folder(file));

  std::vector<std::pair<std::string, double>> timings;
  CGAL::Real_timer timer;
  timer.start();
  Mesh input;
  const SAC::Input_report report = SAC::read_input(file, input);
  timings.emplace_back("read", timer.time());
  timer.reset();
  const SAC::Wrap_mode wrap = wrap_mode(args);
  // the work mesh and the axes; with no plane on a surface of higher genus, the search goes on
  // on its genus-zero wrap
  std::vector<std::pair<std::string, double>> steps;
  const SAC::Surface_symmetry_axes<Mesh> found = naming_file(file, [&] {
    return SAC::extract_surface_symmetry_axes(
      input, SAC::parameters::number_of_work_vertices(std::size_t(target),
               SAC::parameters::wrap_mode(wrap,
                 SAC::parameters::symmetry_threshold(threshold,
                   SAC::parameters::timings_output(std::back_inserter(steps),
                     SAC::parameters::symmetry_kind_selection(kind))))));
  });
  for (const auto& st : steps) {
    auto it = std::find_if(timings.begin(), timings.end(), [&](const auto& t) { return t.first == st.first; });
    if (it == timings.end())
      timings.push_back(st);
    else
      it->second += st.second;
  }
  if (found.searched_on_wrap)
    console() << file << ": "
              << (kind == SAC::Symmetry_kind_selection::intrinsic ? "intrinsic symmetries need genus zero"
                                                                  : "no symmetry plane")
              << " on the genus-" << found.surface_genus
              << " surface; searching intrinsic symmetry on its genus-zero wrap\n";
  const std::vector<SAC::Symmetry_axis<Point>>& axes = found.axes;
  const std::vector<SAC::Symmetry_plane>& candidates = found.plane_candidates;
  const SAC::Work_mesh<Mesh>& work = *found.work_mesh;
  timer.reset();

  const double sqrt_area = std::sqrt(report.area);
  console() << file << ": " << num_vertices(input) << " vertices, work mesh "
            << num_vertices(work.mesh()) << " vertices"
            << (work.genus() > 0 ? " (genus " + std::to_string(work.genus()) + ")" : "") << "\n";
  console() << "plane candidates (delta = mean reflection distance / sqrt(area)):\n";
  for (const auto& c : candidates)
    console() << "  normal (" << std::fixed << std::setprecision(4) << c.normal[0] << ", "
              << c.normal[1] << ", " << c.normal[2] << ")  delta " << std::setprecision(5)
              << c.delta_before_refinement << " -> " << c.delta
              << (c.accepted ? "  accepted" : "") << "\n";
  console().unsetf(std::ios::fixed);
  if (axes.empty()) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : candidates)
      best = std::min(best, c.delta);
    console() << "no reflective symmetry";
    if (kind != SAC::Symmetry_kind_selection::intrinsic)
      console() << ": best delta " << best << " (threshold " << threshold << ")";
    if (kind != SAC::Symmetry_kind_selection::extrinsic)
      console() << (kind == SAC::Symmetry_kind_selection::intrinsic ? ": " : "; ")
                << (work.genus() > 0 ? "no intrinsic search on a surface of higher genus (--wrap never)"
                                     : "no intrinsic self-map of positive quality");
    console() << "\n";
    return exit_no_symmetry;
  }

  // file vertex ids <-> mesh vertex ids
  const std::size_t n_file = report.input_points.size();
  const std::vector<std::size_t>& file_of_vertex = report.mesh_vertex_to_input_vertex;
  auto input_vertex_of_work_vertex = [&](std::size_t w) { return work.input_vertex(w); };


  create_output_directory(out_dir);
  const auto& best = axes.front();
  {
    Output_file map_file(out_dir / "symmetry_map.txt");
    std::ofstream& map = map_file.stream();
    for (std::size_t i = 0; i < n_file; ++i) {
      map << file_of_vertex[best.input_map[mesh_vertex_of_file_vertex(report, input, i)]] << "\n";
    }
    map_file.commit();
  }
  {
    std::vector<std::vector<Point>> polylines;
    for (const auto& a : axes)
      polylines.push_back(a.polyline);
    write_closed_polylines((out_dir / "axes.polylines.txt").string(), polylines);
  }
  std::vector<std::vector<std::size_t>> axis_ids;
  for (const auto& a : axes) {
    std::vector<std::size_t> ids;
    for (std::size_t w : a.loop) {
      const std::size_t id = file_of_vertex[input_vertex_of_work_vertex(w)];
      if (ids.empty() || ids.back() != id)
        ids.push_back(id);
    }
    while (ids.size() > 1 && ids.front() == ids.back())
      ids.pop_back();
    axis_ids.push_back(ids);
  }
  {
    // f on the input vertices (Euclidean for a plane; for an intrinsic map, the geodesic f of
    // the work vertex at the input vertex), the axis of the best symmetry in a contrasting colour
    std::vector<double> f(num_vertices(input));
    double fmax = 0;
    for (auto v : input.vertices()) {
      if (best.kind == SAC::Symmetry_kind::intrinsic) {
        const auto& loc = work.input_vertex_location(v.idx());
        const Mesh& wm = work.mesh();
        const auto h = wm.halfedge(loc.first);
        f[v.idx()] = loc.second[0] * best.image_distance[wm.source(h).idx()] +
                     loc.second[1] * best.image_distance[wm.target(h).idx()] +
                     loc.second[2] * best.image_distance[wm.target(wm.next(h)).idx()];
      } else
        f[v.idx()] = std::sqrt(CGAL::squared_distance(
          input.point(v), input.point(Mesh::Vertex_index(Mesh::size_type(best.input_map[v.idx()])))));
      fmax = std::max(fmax, f[v.idx()]);
    }
    std::vector<std::array<int, 3>> colours(num_vertices(input));
    for (std::size_t v = 0; v < colours.size(); ++v)
      colours[v] = ramp_colour(fmax > 0 ? f[v] / fmax : 0);
    // the picture's colours: a tube marks the axis there
    const std::vector<Colour> picture_colours = pictures.enabled() ? colours : std::vector<Colour>();
    for (std::size_t w : best.loop)
      colours[input_vertex_of_work_vertex(w)] = {255, 0, 255};
    const std::filesystem::path ply = out_dir / (std::filesystem::path(file).stem().string() + ".symmetry.ply");
    write_coloured_ply(ply.string(), input, colours);
    if (pictures.enabled()) { // the mirror distance, the axis as a tube, seen along the symmetry plane
      Axis_figure figure;
      figure.mesh = &input;
      figure.colours = picture_colours;
      figure.axis = best.polyline;
      figure.plane = best.plane;
      Axis_views views = axis_views({figure}, {}, pictures.aspect());
      pictures.add_scene(std::filesystem::path(ply).replace_extension(".png"), std::move(views.scene),
                         axis_views_caption({std::filesystem::path(file).filename().string()}, views.layout,
                                            "best axis (magenta); mirror distance: blue 0 to red max"));
    }
  }
  timings.emplace_back("write", timer.time());
  {
    Output_file js_file(out_dir / "axes.json");
    std::ofstream& js = js_file.stream();
    js << "{\n  \"format_version\": " << json_format_version << ",\n  \"mesh\": " << json_string(file) << ",\n  \"input_vertices\": " << n_file
       << ",\n  \"work_vertices\": " << num_vertices(work.mesh()) << ",\n  \"area\": "
       << json_number(report.area) << ",\n  \"axes\": [";
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const auto& a = axes[k];
      js << (k ? "," : "") << "\n    {\"kind\": \""
         << (a.kind == SAC::Symmetry_kind::intrinsic ? "intrinsic" : "extrinsic")
         << "\", \"quality\": " << json_number(a.quality);
      if (a.plane)
        js << ", \"delta\": " << json_number(a.plane->delta) << ", \"plane\": ["
           << json_number(a.plane->normal[0]) << ", " << json_number(a.plane->normal[1]) << ", "
           << json_number(a.plane->normal[2]) << ", " << json_number(a.plane->offset) << "]";
      js << ", \"length\": " << json_number(a.length) << ",\n     \"points\": [";
      for (std::size_t i = 0; i < a.polyline.size(); ++i)
        js << (i ? ", " : "") << "[" << json_number(a.polyline[i].x()) << ", "
           << json_number(a.polyline[i].y()) << ", " << json_number(a.polyline[i].z()) << "]";
      js << "],\n     \"input_vertex_ids\": [";
      for (std::size_t i = 0; i < axis_ids[k].size(); ++i)
        js << (i ? ", " : "") << axis_ids[k][i];
      js << "]}";
    }
    js << "\n  ],\n  \"candidates\": [";
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const auto& c = candidates[k];
      js << (k ? "," : "") << "\n    {\"plane\": [" << json_number(c.normal[0]) << ", "
         << json_number(c.normal[1]) << ", " << json_number(c.normal[2]) << ", "
         << json_number(c.offset) << "], \"delta_initial\": " << json_number(c.delta_before_refinement)
         << ", \"delta\": " << json_number(c.delta) << ", \"accepted\": "
         << (c.accepted ? "true" : "false") << "}";
    }
    js << "\n  ],\n";
    write_timings_json(js, timings);
    js << "\n}\n";
    js_file.commit();
  }

  console() << axes.size() << (axes.size() == 1 ? " axis" : " axes") << " (best first):\n";
  for (const auto& a : axes) {
    console() << "  " << (a.plane ? "extrinsic" : "intrinsic") << "  quality " << std::setprecision(4) << a.quality;
    if (a.plane)
      console() << "  delta " << a.plane->delta;
    console() << "  length " << a.length << " (" << a.length / sqrt_area << " sqrt(area))  " << a.loop.size()
              << " loop vertices\n";
  }
  console() << "timings:\n";
  print_timings(console(), timings, "");
  console() << "wrote " << (out_dir / "axes.json").string() << ", symmetry_map.txt, "
            << "axes.polylines.txt, " << std::filesystem::path(file).stem().string()
            << ".symmetry.ply in " << out_dir.string() << "\n";
  pictures.draw();
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_AXES_H
