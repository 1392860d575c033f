// symaxis axes MESH [--out DIR] [--kind auto|extrinsic|intrinsic]: the reflective symmetries of a
// surface (planes, or intrinsic self-maps when no plane is accepted) and their axis curves.
#ifndef SYMAXIS_COMMAND_AXES_H
#define SYMAXIS_COMMAND_AXES_H

#include "command_info.h"
#include "common.h"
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

inline int run_axes(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, {"png"}, {"out", "vertices", "threshold", "wrap", "kind", "size", "view", "up"});
  if (args.positional().size() != 1)
    throw Usage_error("usage: symaxis axes MESH [--out DIR] [--vertices N] [--threshold T] "
                      "[--kind auto|extrinsic|intrinsic] [--threads N] [--png [--size WxH]]");
  Pictures pictures(args); // checks --size, --view and --up before the long steps
  const std::string kind_name = args.get("kind", "auto");
  SAC::Symmetry_kind_selection kind = SAC::Symmetry_kind_selection::automatic;
  if (kind_name == "extrinsic")
    kind = SAC::Symmetry_kind_selection::extrinsic;
  else if (kind_name == "intrinsic")
    kind = SAC::Symmetry_kind_selection::intrinsic;
  else if (kind_name != "auto")
    throw Usage_error("--kind expects auto, extrinsic or intrinsic, got '" + kind_name + "'");
  const std::string file = args.positional()[0];
  const std::size_t target = work_vertex_count(args);
  const double threshold = positive_option(args, "threshold", SAC::Symmetry_axes_settings().symmetry_threshold);
  const std::filesystem::path out_dir = output_directory(args, std::filesystem::path(file).stem().string());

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
  const SAC::Surface_symmetry_axes<Mesh> found = SAC::extract_surface_symmetry_axes(
    input, SAC::parameters::number_of_work_vertices(std::size_t(target),
             SAC::parameters::wrap_mode(wrap,
               SAC::parameters::symmetry_threshold(threshold,
                 SAC::parameters::timings_output(std::back_inserter(steps),
                   SAC::parameters::symmetry_kind_selection(kind))))));
  for (const auto& st : steps) {
    auto it = std::find_if(timings.begin(), timings.end(), [&](const auto& t) { return t.first == st.first; });
    if (it == timings.end())
      timings.push_back(st);
    else
      it->second += st.second;
  }
  if (found.searched_on_wrap)
    std::cout << file << ": no symmetry plane on the genus-" << found.surface_genus
              << " surface; searching intrinsic symmetry on its genus-zero wrap\n";
  const std::vector<SAC::Symmetry_axis<Point>>& axes = found.axes;
  const std::vector<SAC::Symmetry_plane>& candidates = found.plane_candidates;
  const SAC::Work_mesh<Mesh>& work = *found.work_mesh;
  timer.reset();

  const double sqrt_area = std::sqrt(report.area);
  std::cout << file << ": " << num_vertices(input) << " vertices, work mesh "
            << num_vertices(work.mesh()) << " vertices"
            << (work.genus() > 0 ? " (genus " + std::to_string(work.genus()) + ")" : "") << "\n";
  std::cout << "plane candidates (delta = mean reflection distance / sqrt(area)):\n";
  for (const auto& c : candidates)
    std::cout << "  normal (" << std::fixed << std::setprecision(4) << c.normal[0] << ", "
              << c.normal[1] << ", " << c.normal[2] << ")  delta " << std::setprecision(5)
              << c.delta_before_refinement << " -> " << c.delta
              << (c.accepted ? "  accepted" : "") << "\n";
  std::cout.unsetf(std::ios::fixed);
  if (axes.empty()) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : candidates)
      best = std::min(best, c.delta);
    std::cout << "no reflective symmetry";
    if (kind != SAC::Symmetry_kind_selection::intrinsic)
      std::cout << ": best delta " << best << " (threshold " << threshold << ")";
    if (kind != SAC::Symmetry_kind_selection::extrinsic)
      std::cout << (kind == SAC::Symmetry_kind_selection::intrinsic ? ": " : "; ")
                << (work.genus() > 0 ? "no intrinsic search on a surface of higher genus (--wrap never)"
                                     : "no intrinsic self-map of positive quality");
    std::cout << "\n";
    return exit_no_symmetry;
  }

  // file vertex ids <-> mesh vertex ids
  const std::size_t n_file = report.input_points.size();
  const std::vector<std::size_t>& file_of_vertex = report.mesh_vertex_to_input_vertex;
  auto nearest_mesh_vertex = [&](const std::array<double, 3>& p) {
    std::size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (auto v : input.vertices()) {
      const double d = CGAL::squared_distance(input.point(v), Point(p[0], p[1], p[2]));
      if (d < bd) {
        bd = d;
        best = v.idx();
      }
    }
    return best;
  };
  auto input_vertex_of_work_vertex = [&](std::size_t w) { return work.input_vertex(w); };


  std::filesystem::create_directories(out_dir);
  const auto& best = axes.front();
  {
    std::ofstream map((out_dir / "symmetry_map.txt").string());
    for (std::size_t i = 0; i < n_file; ++i) {
      std::size_t v = report.input_vertex_to_mesh_vertex[i];
      if (v == SAC::Input_report::no_vertex)
        v = nearest_mesh_vertex(report.input_points[i]);
      map << file_of_vertex[best.input_map[v]] << "\n";
    }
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
    for (std::size_t w : best.loop)
      colours[input_vertex_of_work_vertex(w)] = {255, 0, 255};
    const std::filesystem::path ply = out_dir / (std::filesystem::path(file).stem().string() + ".symmetry.ply");
    write_coloured_ply(ply.string(), input, colours);
    pictures.add(ply, input);
  }
  timings.emplace_back("write", timer.time());
  {
    std::ofstream js((out_dir / "axes.json").string());
    js << "{\n  \"mesh\": " << json_string(file) << ",\n  \"input_vertices\": " << n_file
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
    js << "\n  ],\n  \"timings_s\": {";
    for (std::size_t k = 0; k < timings.size(); ++k)
      js << (k ? ", " : "") << json_string(timings[k].first) << ": " << json_number(timings[k].second);
    js << "}\n}\n";
  }

  std::cout << axes.size() << (axes.size() == 1 ? " axis" : " axes") << " (best first):\n";
  for (const auto& a : axes) {
    std::cout << "  " << (a.plane ? "extrinsic" : "intrinsic") << "  quality " << std::setprecision(4) << a.quality;
    if (a.plane)
      std::cout << "  delta " << a.plane->delta;
    std::cout << "  length " << a.length << " (" << a.length / sqrt_area << " sqrt(area))  " << a.loop.size()
              << " loop vertices\n";
  }
  std::cout << "timings:\n";
  print_timings(std::cout, timings, "");
  std::cout << "wrote " << (out_dir / "axes.json").string() << ", symmetry_map.txt, "
            << "axes.polylines.txt, " << std::filesystem::path(file).stem().string()
            << ".symmetry.ply in " << out_dir.string() << "\n";
  pictures.draw();
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_AXES_H
