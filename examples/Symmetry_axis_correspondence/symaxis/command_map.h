// symaxis map: a dense map between two surfaces.
#ifndef SYMAXIS_COMMAND_MAP_H
#define SYMAXIS_COMMAND_MAP_H

#include "common.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/blended_intrinsic_map.h>

#include <CGAL/Real_timer.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

namespace symaxis {

namespace map_detail {

namespace SAC = CGAL::Symmetry_axis_correspondence;

// file vertex id of every mesh vertex (the first file vertex merged into it)
inline std::vector<std::size_t> file_ids(const SAC::Input_report& report, const Mesh& mesh)
{
  std::vector<std::size_t> ids(num_vertices(mesh), SAC::Input_report::no_vertex);
  for (std::size_t i = 0; i < report.input_vertex_to_mesh_vertex.size(); ++i) {
    const std::size_t v = report.input_vertex_to_mesh_vertex[i];
    if (v != SAC::Input_report::no_vertex && ids[v] == SAC::Input_report::no_vertex)
      ids[v] = i;
  }
  return ids;
}

// the input mesh vertex nearest to work vertex w (largest barycentric weight of its location)
inline std::size_t input_vertex_of_work_vertex(const SAC::Work_mesh<Mesh>& work, std::size_t w)
{
  const auto& loc = work.work_vertex_location(w);
  const int k = int(std::max_element(loc.second.begin(), loc.second.end()) - loc.second.begin());
  const Mesh& input = work.input_mesh();
  auto h = input.halfedge(loc.first);
  for (int j = 0; j < k; ++j)
    h = input.next(h);
  return std::size_t(input.source(h).idx());
}

// the mesh vertex of file vertex i (the nearest one for a point no face uses)
inline std::size_t mesh_vertex_of_file_vertex(const SAC::Input_report& report, const Mesh& mesh, std::size_t i)
{
  const std::size_t v = report.input_vertex_to_mesh_vertex[i];
  if (v != SAC::Input_report::no_vertex)
    return v;
  const Point p(report.input_points[i][0], report.input_points[i][1], report.input_points[i][2]);
  std::size_t best = 0;
  double bd = std::numeric_limits<double>::infinity();
  for (auto u : mesh.vertices()) {
    const double d = CGAL::squared_distance(mesh.point(u), p);
    if (d < bd) {
      bd = d;
      best = u.idx();
    }
  }
  return best;
}

// colour by position in the bounding box
inline std::vector<std::array<int, 3>> position_colours(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  std::vector<std::array<int, 3>> c(num_vertices(mesh));
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    auto channel = [&](int d, double x) {
      const double lo = box.min(d), hi = box.max(d);
      return int(std::lround(255.0 * (hi > lo ? (x - lo) / (hi - lo) : 0.5)));
    };
    c[v.idx()] = {channel(0, p.x()), channel(1, p.y()), channel(2, p.z())};
  }
  return c;
}

} // namespace map_detail

inline int run_map(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  using namespace map_detail;
  const Arguments args(argv, {}, {"out", "method", "vertices", "candidates"});
  if (args.positional().size() != 2)
    throw Usage_error("usage: symaxis map A B [--method bim] [--out DIR] [--vertices N] [--candidates N]");
  const std::string method = args.get("method", "bim");
  if (method == "symaxis")
    throw Usage_error("--method symaxis needs the extrapolation stage, not in this version; use --method bim");
  if (method != "bim")
    throw Usage_error("unknown --method '" + method + "' (bim)");
  const std::string file_a = args.positional()[0], file_b = args.positional()[1];
  const long target = args.get_integer("vertices", 10000);
  if (target < 4)
    throw Usage_error("--vertices must be at least 4");
  const long candidates = args.get_integer("candidates", 1000);
  if (candidates < 1)
    throw Usage_error("--candidates must be at least 1");
  const std::string stem_a = std::filesystem::path(file_a).stem().string();
  const std::string stem_b = std::filesystem::path(file_b).stem().string();
  const std::filesystem::path out_dir = args.get("out", stem_a + "_to_" + stem_b);

  std::vector<std::pair<std::string, double>> timings;
  CGAL::Real_timer timer, total;
  timer.start();
  total.start();
  Mesh mesh_a, mesh_b;
  const SAC::Input_report report_a = SAC::read_input(file_a, mesh_a);
  const SAC::Input_report report_b = SAC::read_input(file_b, mesh_b);
  timings.emplace_back("read", timer.time());
  timer.reset();
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(target));
  const SAC::Work_mesh<Mesh> work_a(mesh_a, np), work_b(mesh_b, np);
  timings.emplace_back("work meshes", timer.time());
  timer.reset();
  const SAC::Conformal_surface<Mesh> surface_a(work_a.mesh()), surface_b(work_b.mesh());
  timings.emplace_back("geodesics and flattening", timer.time());
  timer.reset();
  const SAC::Blended_map<Mesh> result = SAC::blended_intrinsic_map(
    work_a, surface_a, work_b, surface_b,
    SAC::parameters::maximum_number_of_candidate_maps(std::size_t(candidates)));
  for (const auto& t : result.timings)
    timings.push_back(t);
  timer.reset();

  // outputs, in file vertex ids
  std::filesystem::create_directories(out_dir);
  const std::vector<std::size_t> ids_b = file_ids(report_b, mesh_b);
  const std::size_t n_file_a = report_a.input_points.size();
  {
    std::ofstream out((out_dir / "map.txt").string());
    out << std::setprecision(9);
    for (std::size_t i = 0; i < n_file_a; ++i) {
      const std::size_t v = mesh_vertex_of_file_vertex(report_a, mesh_a, i);
      const auto& loc = result.map.image(v);
      const std::array<double, 3> w = SAC::Surface_map<Mesh>::weights_in_face_order(loc);
      out << ids_b[result.map.nearest_target_vertex(v)] << ' ' << loc.first.idx() << ' ' << w[0] << ' '
          << w[1] << ' ' << w[2] << '\n';
    }
  }
  const std::vector<std::array<int, 3>> colours_a = position_colours(mesh_a);
  write_coloured_ply((out_dir / (stem_a + ".colored.ply")).string(), mesh_a, colours_a);
  write_coloured_ply((out_dir / (stem_b + ".colored.ply")).string(), mesh_b, result.map.push_forward(colours_a));
  timings.emplace_back("write", timer.time());

  const std::vector<std::size_t> ids_a = file_ids(report_a, mesh_a);
  auto triplet_ids = [&](const std::array<std::size_t, 3>& t, const SAC::Work_mesh<Mesh>& work,
                         const std::vector<std::size_t>& ids) {
    std::string s = "[";
    for (int k = 0; k < 3; ++k)
      s += (k ? ", " : "") + std::to_string(ids[input_vertex_of_work_vertex(work, t[k])]);
    return s + "]";
  };
  {
    std::ofstream js((out_dir / "summary.json").string());
    js << "{\n  \"method\": \"bim\",\n  \"source\": " << json_string(file_a) << ",\n  \"target\": "
       << json_string(file_b) << ",\n  \"source_vertices\": " << n_file_a << ",\n  \"target_vertices\": "
       << report_b.input_points.size() << ",\n  \"work_vertices\": [" << num_vertices(work_a.mesh()) << ", "
       << num_vertices(work_b.mesh()) << "],\n  \"number_of_candidate_triplets\": "
       << result.number_of_candidate_triplets << ",\n  \"number_of_candidate_maps\": "
       << result.number_of_evaluated_maps << ",\n  \"mean_confidence\": " << json_number(result.mean_confidence)
       << ",\n  \"blended\": [";
    for (std::size_t k = 0; k < result.blended_triplets.size(); ++k)
      js << (k ? "," : "") << "\n    {\"source\": " << triplet_ids(result.blended_triplets[k].source, work_a, ids_a)
         << ", \"target\": " << triplet_ids(result.blended_triplets[k].target, work_b, ids_b)
         << ", \"confidence\": " << json_number(result.blended_confidences[k]) << "}";
    js << "\n  ],\n  \"timings_s\": {";
    for (std::size_t k = 0; k < timings.size(); ++k)
      js << (k ? ", " : "") << json_string(timings[k].first) << ": " << json_number(timings[k].second);
    js << "}\n}\n";
  }
  std::cout << file_a << " -> " << file_b << " (method bim)\n"
            << "  work meshes " << num_vertices(work_a.mesh()) << " / " << num_vertices(work_b.mesh())
            << " vertices, feature points " << surface_a.feature_points().size() << " / "
            << surface_b.feature_points().size() << "\n"
            << "  candidate triplets " << result.number_of_candidate_triplets << ", maps evaluated "
            << result.number_of_evaluated_maps << ", blended " << result.blended_triplets.size()
            << ", mean confidence " << result.mean_confidence << "\n  time";
  for (const auto& t : timings)
    std::cout << "  " << t.first << " " << std::setprecision(3) << t.second << " s";
  std::cout << "\n  total " << total.time() << " s\n  wrote " << (out_dir / "map.txt").string() << ", summary.json, "
            << stem_a << ".colored.ply, " << stem_b << ".colored.ply\n";
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_MAP_H
