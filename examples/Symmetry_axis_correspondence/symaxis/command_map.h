// symaxis map: a dense map between two surfaces, by the symmetry-axis method (default) or BIM.
#ifndef SYMAXIS_COMMAND_MAP_H
#define SYMAXIS_COMMAND_MAP_H

#include "analysis_cache.h"
#include "common.h"
#include "map_quality_output.h"
#include "map_summary.h"
#include "file_vertices.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/Map_quality.h>
#include <CGAL/Symmetry_axis_correspondence/Pair_plausibility.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/blended_intrinsic_map.h>
#include <CGAL/find_surface_correspondence.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_invoke.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

namespace symaxis {

namespace map_detail {

namespace SAC = CGAL::Symmetry_axis_correspondence;

// --axis-pairs / --feature-pairs: one pair "i j" of 0-based file vertex ids of A and B per
// line, '#' starting a comment; returned as mesh vertex pairs
inline std::vector<std::pair<std::size_t, std::size_t>>
read_vertex_pairs(const std::string& file, const SAC::Input_report& report_a, const Mesh& mesh_a,
                  const SAC::Input_report& report_b, const Mesh& mesh_b)
{
  std::ifstream in(file);
  if (!in)
    throw SAC::Input_error(file, SAC::Input_problem::missing_file, "cannot open the file for reading");
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    text = text.substr(0, text.find('#'));
    std::istringstream ls(text);
    double i, j;
    if (!(ls >> i)) {
      if (text.find_first_not_of(" \t\r") != std::string::npos)
        SAC::ground_truth_fail(file, SAC::Input_problem::unreadable_file, line, "expected two vertex ids");
      continue;
    }
    std::string rest;
    if (!(ls >> j) || (ls >> rest))
      SAC::ground_truth_fail(file, SAC::Input_problem::unreadable_file, line, "expected two vertex ids");
    const std::size_t a = SAC::ground_truth_index(i, report_a.input_points.size(), file, line, "vertex of A");
    const std::size_t b = SAC::ground_truth_index(j, report_b.input_points.size(), file, line, "vertex of B");
    pairs.emplace_back(mesh_vertex_of_file_vertex(report_a, mesh_a, a), mesh_vertex_of_file_vertex(report_b, mesh_b, b));
  }
  return pairs;
}

// map.txt, p2p.txt, the coloured meshes `coloured_a` and `coloured_b` (A.colored.ply, with the
// quality per vertex of `quality`, and B.colored.ply), both side by side in map.ply, and the
// quality files (shared by every method), in file vertex ids; `caption` is the caption of
// map.ply's picture
inline void write_map_files(const std::filesystem::path& out_dir, const SAC::Surface_map<Mesh>& map,
                            const SAC::Input_report& report_a, const Mesh& mesh_a, const SAC::Input_report& report_b,
                            const Mesh& mesh_b, const std::string& coloured_a, const std::string& coloured_b,
                            const Map_quality_report& quality, const std::string& source_name, Pictures& pictures,
                            const std::string& caption)
{
  create_output_directory(out_dir);
  const std::vector<std::size_t>& ids_b = file_ids(report_b, mesh_b);
  const std::size_t n_file_a = report_a.input_points.size();
  const std::vector<std::array<int, 3>> colours_a = position_colours(mesh_a);
  const std::vector<std::array<int, 3>> colours_b = map.push_forward(colours_a);
  // map.ply: B turned into A's pose by the map itself (a few thousand of its vertex pairs)
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const std::size_t step = std::max<std::size_t>(1, num_vertices(mesh_a) / 2000);
  for (std::size_t v = 0; v < num_vertices(mesh_a); v += step)
    pairs.emplace_back(v, map.nearest_target_vertex(v));
  Mesh side_by_side;
  // five independent text files: written at once
  tbb::parallel_invoke(
    [&] {
      Output_file out_file(out_dir / "map.txt");
      std::ofstream& out = out_file.stream();
      out << std::setprecision(9);
      for (std::size_t i = 0; i < n_file_a; ++i) {
        const std::size_t v = mesh_vertex_of_file_vertex(report_a, mesh_a, i);
        const auto& loc = map.image(v);
        const std::array<double, 3> w = SAC::Surface_map<Mesh>::weights_in_face_order(loc);
        out << ids_b[map.nearest_target_vertex(v)] << ' ' << loc.first.idx() << ' ' << w[0] << ' ' << w[1] << ' '
            << w[2] << '\n';
      }
      out_file.commit();
    },
    [&] {
      write_output_file(out_dir / "p2p.txt", [&](std::ostream& out) {
        for (std::size_t i = 0; i < n_file_a; ++i)
          out << ids_b[map.nearest_target_vertex(mesh_vertex_of_file_vertex(report_a, mesh_a, i))] << '\n';
      });
    },
    [&] { write_coloured_ply((out_dir / coloured_a).string(), mesh_a, colours_a, &quality.vertex_quality); },
    [&] { write_coloured_ply((out_dir / coloured_b).string(), mesh_b, colours_b); },
    [&] {
      side_by_side =
        write_side_by_side_ply((out_dir / "map.ply").string(), mesh_a, mesh_b, colours_a, colours_b, pairs);
    });
  pictures.add(out_dir / "map.ply", side_by_side, caption);
  write_quality_files(out_dir, quality, report_a, mesh_a, source_name, pictures);
}

// the caption of map.png: the two meshes (A on the left in the automatic view) and the map kept
inline std::string map_caption(const Mapped_pair& p, const Pictures& pictures, const std::string& method,
                               double confidence)
{
  const bool sides = pictures.automatic_camera();
  return std::filesystem::path(p.file_a).filename().string() + (sides ? " (left)" : "") + " -> " +
         std::filesystem::path(p.file_b).filename().string() + (sides ? " (right)" : "") + ": " + method +
         ", confidence " + format("%.2f", confidence);
}

// progress messages on stderr unless --quiet
struct Progress
{
  bool quiet;
  CGAL::Real_timer clock;
  explicit Progress(bool q) : quiet(q) { clock.start(); }
  void operator()(const std::string& what)
  {
    if (!quiet)
      std::cerr << "[" << std::fixed << std::setprecision(1) << clock.time() << " s] " << what << std::endl
                << std::defaultfloat;
  }
};

// --refinement N: rounds of refinement of the blended map by geodesic landmarks (0: none)
inline std::size_t refinement_iterations(const Arguments& args)
{
  const long n = args.get_integer("refinement", long(SAC::Dense_map_settings().number_of_refinement_iterations));
  if (n < 0)
    throw Usage_error("--refinement must be 0 or more");
  return std::size_t(n);
}

// --refinement-stiffness S: how strongly the refinement holds the local scale of distances at 1
// (default inf: nearly isometric surfaces; 0.3 for shapes of different proportions)
inline double refinement_stiffness(const Arguments& args)
{
  if (!args.has("refinement-stiffness"))
    return SAC::Dense_map_settings().refinement_scale_stiffness;
  const std::string text = args.get("refinement-stiffness", "");
  char* end = nullptr;
  const double s = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(s >= 0.0))
    throw Usage_error("--refinement-stiffness expects a number >= 0 or inf, not '" + text + "'");
  return s;
}

// --extremity-refit R: radius (fraction of sqrt(area)) of the disks around the feature points
// refitted rigidly before the refinement (0: none)
inline double extremity_refit_radius(const Arguments& args)
{
  return non_negative_option(args, "extremity-refit", SAC::Dense_map_settings().extremity_refit_radius);
}

// --refinement-scale-radius R: radius (fraction of sqrt(area)) over which the refinement averages
// the map's local scale (0: scale 1, isometric surfaces)
inline double refinement_scale_radius(const Arguments& args)
{
  return non_negative_option(args, "refinement-scale-radius", SAC::Dense_map_settings().refinement_scale_radius);
}

// --candidates N: the number of candidate triplet maps of the Blended Intrinsic Maps evaluated
inline std::size_t candidate_maps(const Arguments& args)
{
  const long n =
    args.get_integer("candidates", long(SAC::Blended_intrinsic_map_settings().maximum_number_of_candidate_maps));
  if (n < 1)
    throw Usage_error("--candidates must be at least 1");
  return std::size_t(n);
}

// the named parameters of the refinement given on the command line
inline auto refinement_parameters(const Arguments& args)
{
  return SAC::parameters::number_of_refinement_iterations(
    refinement_iterations(args),
    SAC::parameters::refinement_scale_stiffness(
      refinement_stiffness(args),
      SAC::parameters::refinement_scale_radius(
        refinement_scale_radius(args), SAC::parameters::extremity_refit_radius(extremity_refit_radius(args)))));
}

// the files written, and the timing table, at the end of the report
inline void report_outputs(const std::filesystem::path& out_dir, const std::vector<std::string>& files,
                           const Timings& timings)
{
  print_pair_timings(console(), timings);
  console() << "wrote in " << out_dir.string() << ":";
  for (const std::string& f : files)
    console() << " " << f;
  console() << "\n";
}

// the files of one direction of a Blended Intrinsic Maps run
inline void write_bim_direction(const Mapped_pair& p, const SAC::Blended_map<Mesh>& result,
                                const Map_quality_report& quality, const std::filesystem::path& out_dir,
                                Timings timings, Pictures& pictures)
{
  CGAL::Real_timer timer;
  timer.start();
  write_map_files(out_dir, result.map, p.report_a, p.mesh_a, p.report_b, p.mesh_b, p.coloured_file_a(),
                  p.coloured_file_b(), quality, std::filesystem::path(p.file_a).filename().string(), pictures,
                  map_caption(p, pictures, "Blended Intrinsic Maps", result.mean_confidence));
  timings.emplace_back("write", timer.time());
  write_output_file(out_dir / "summary.json",
                    [&](std::ostream& js) { js << bim_summary_json(p, result, quality_json(quality), timings); });
  print_verdict(quality.quality);
  console() << p.file_a << " -> " << p.file_b << ": Blended Intrinsic Maps, confidence "
            << std::setprecision(3) << result.mean_confidence << "\n"
            << "  work meshes " << result.number_of_work_vertices[0] << " / " << result.number_of_work_vertices[1]
            << " vertices, feature points " << result.number_of_feature_points[0] << " / "
            << result.number_of_feature_points[1] << "\n"
            << "  candidate triplets " << result.number_of_candidate_triplets << ", maps evaluated "
            << result.number_of_evaluated_maps << ", blended " << result.blended_triplets.size() << "\n";
  report_outputs(out_dir,
                 {"map.txt", "p2p.txt", "summary.json", p.coloured_file_a(), p.coloured_file_b(),
                  "map.ply", "vertex_quality.txt", "quality.ply"},
                 timings);
}

// exit_failed_verdict under --strict when a verdict is failed, else exit_ok
inline int verdict_exit_code(const Arguments& args, std::initializer_list<const Map_quality_report*> reports)
{
  for (const Map_quality_report* r : reports)
    if (r != nullptr && args.has("strict") && r->quality.verdict == SAC::Map_verdict::failed)
      return exit_failed_verdict;
  return exit_ok;
}

inline int run_map_bim(const Mapped_pair& p, const Arguments& args, const std::filesystem::path& out_dir,
                       std::size_t target, const Timings& timings, Progress& progress, Pictures& pictures)
{
  const auto np = SAC::parameters::number_of_work_vertices(
    target, SAC::parameters::wrap_mode(
              wrap_mode(args), SAC::parameters::maximum_number_of_candidate_maps(candidate_maps(args),
                                                                                  refinement_parameters(args))));
  progress("blended intrinsic maps: work meshes, geodesics, flattening, candidate maps, blend, refinement");
  // the analyses kept here, so that the maps' quality is measured on the work meshes
  CGAL::Real_timer timer;
  timer.start();
  std::optional<SAC::Work_mesh<Mesh>> work_a, work_b;
  naming_file(p.file_a + " -> " + p.file_b, [&] {
    SAC::run_both([&] { work_a.emplace(p.mesh_a, np); }, [&] { work_b.emplace(p.mesh_b, np); });
    return 0;
  });
  const double t_work = timer.time();
  timer.reset();
  std::optional<SAC::Conformal_surface<Mesh>> surface_a, surface_b;
  SAC::run_both([&] { surface_a.emplace(work_a->mesh(), np); }, [&] { surface_b.emplace(work_b->mesh(), np); });
  Timings all = timings;
  all.emplace_back("work meshes", t_work);
  all.emplace_back("geodesics and flattening", timer.time());
  Timings reverse_timings = all;
  const SAC::Blended_map<Mesh> result = naming_file(
    p.file_a + " -> " + p.file_b, [&] { return SAC::blended_intrinsic_map(*work_a, *surface_a, *work_b, *surface_b, np); });
  all.insert(all.end(), result.timings.begin(), result.timings.end());
  std::optional<SAC::Blended_map<Mesh>> reverse;
  if (args.has("reverse")) {
    progress("the reverse map: blended intrinsic maps from " + p.file_b + " to " + p.file_a);
    reverse.emplace(naming_file(p.file_b + " -> " + p.file_a, [&] {
      return SAC::blended_intrinsic_map(*work_b, *surface_b, *work_a, *surface_a, np);
    }));
    reverse_timings.insert(reverse_timings.end(), reverse->timings.begin(), reverse->timings.end());
  }
  progress("measuring the quality of the map");
  const Map_quality_report quality = work_map_quality(*work_a, *surface_a, *work_b, *surface_b, *result.work_map,
                                                      reverse ? &*reverse->work_map : nullptr, std::nullopt);
  all.emplace_back("quality", quality.quality.evaluation_seconds);
  progress("writing");
  write_bim_direction(p, result, quality, out_dir, all, pictures);
  std::optional<Map_quality_report> reverse_quality;
  if (reverse) {
    reverse_quality = work_map_quality(*work_b, *surface_b, *work_a, *surface_a, *reverse->work_map,
                                       &*result.work_map, std::nullopt);
    reverse_timings.emplace_back("quality", reverse_quality->quality.evaluation_seconds);
    write_bim_direction(p.reversed(), *reverse, *reverse_quality, out_dir / "reverse", reverse_timings, pictures);
  }
  pictures.draw();
  return verdict_exit_code(args, {&quality, reverse_quality ? &*reverse_quality : nullptr});
}

// the files of one direction of a symmetry-axis run
inline void write_symaxis_direction(const Mapped_pair& p, const SAC::Surface_analysis<Mesh>& a,
                                    const SAC::Surface_analysis<Mesh>& b,
                                    const SAC::Surface_correspondence<Mesh>& result, std::size_t given_axis_pairs,
                                    std::size_t given_feature_pairs, const Map_quality_report& quality,
                                    const std::filesystem::path& out_dir, Timings timings, Pictures& pictures)
{
  CGAL::Real_timer timer;
  timer.start();
  const bool from_bim = result.method == SAC::Correspondence_method::blended_intrinsic_maps;
  write_map_files(out_dir, result.map, p.report_a, p.mesh_a, p.report_b, p.mesh_b, p.coloured_file_a(),
                  p.coloured_file_b(), quality, std::filesystem::path(p.file_a).filename().string(), pictures,
                  map_caption(p, pictures,
                              from_bim ? "Blended Intrinsic Maps (kept over the symmetry-axis map)"
                                       : "symmetry-axis map",
                              result.confidence));

  // axes.ply: both inputs side by side, the axis correspondences in matching colours along the
  // first axis, the feature pairs in matching colours, everything else grey
  const SAC::Axis_alignment& al = result.alignment;
  {
    std::vector<std::array<int, 3>> ca(num_vertices(p.mesh_a), std::array<int, 3>{190, 190, 190});
    std::vector<std::array<int, 3>> cb(num_vertices(p.mesh_b), std::array<int, 3>{190, 190, 190});
    for (std::size_t k = 0; k < al.vertex_pairs.size(); ++k) {
      const auto c = ramp_colour(double(k) / double(std::max<std::size_t>(1, al.vertex_pairs.size())));
      paint_around(p.mesh_a, al.vertex_pairs[k].first, c, 1, ca);
      paint_around(p.mesh_b, al.vertex_pairs[k].second, c, 1, cb);
    }
    const std::array<std::array<int, 3>, 6> palette{
      {{230, 25, 75}, {60, 180, 75}, {255, 225, 25}, {0, 130, 200}, {245, 130, 48}, {145, 30, 180}}};
    for (std::size_t k = 0; k < result.feature_pairs.size(); ++k) {
      const auto& c = palette[k % palette.size()];
      const int rings = 3 + int(k / palette.size()); // later pairs repeat a colour with a larger disc
      paint_around(p.mesh_a, result.features_1[result.feature_pairs[k].first].vertex, c, rings, ca);
      paint_around(p.mesh_b, result.features_2[result.feature_pairs[k].second].vertex, c, rings, cb);
    }
    write_side_by_side_ply((out_dir / "axes.ply").string(), p.mesh_a, p.mesh_b, ca, cb, al.vertex_pairs);
    if (pictures.enabled()) { // each aligned axis as a tube, the feature pairs as spheres, from each symmetry plane
      std::vector<Axis_figure> figures(2);
      const SAC::Surface_analysis<Mesh>* analyses[2] = {&a, &b};
      const Mesh* meshes[2] = {&p.mesh_a, &p.mesh_b};
      const std::size_t axis[2] = {al.axis_1, al.axis_2};
      for (int i = 0; i < 2; ++i) {
        figures[i].mesh = meshes[i];
        figures[i].colours.assign(num_vertices(*meshes[i]), Colour{190, 190, 190});
        if (axis[i] < analyses[i]->axes().size()) {
          figures[i].axis = analyses[i]->axes()[axis[i]].polyline;
          figures[i].plane = analyses[i]->axes()[axis[i]].plane;
        }
      }
      for (std::size_t k = 0; k < result.feature_pairs.size(); ++k) {
        const double size = 1 + 0.5 * double(k / palette.size()); // a repeated colour: a larger sphere
        const auto va = Mesh::Vertex_index(Mesh::size_type(result.features_1[result.feature_pairs[k].first].vertex));
        const auto vb = Mesh::Vertex_index(Mesh::size_type(result.features_2[result.feature_pairs[k].second].vertex));
        figures[0].markers.push_back({p.mesh_a.point(va), palette[k % palette.size()], size});
        figures[1].markers.push_back({p.mesh_b.point(vb), palette[k % palette.size()], size});
      }
      Axis_views views = axis_views(figures, al.vertex_pairs, pictures.aspect());
      pictures.add_scene(out_dir / "axes.png", std::move(views.scene),
                         axis_views_caption({std::filesystem::path(p.file_a).filename().string(),
                                             std::filesystem::path(p.file_b).filename().string()},
                                            views.layout,
                                            "aligned symmetry axes (magenta), feature pairs (a colour each)"));
    }
  }
  timings.emplace_back("write", timer.time());

  write_output_file(out_dir / "summary.json", [&](std::ostream& js) {
    js << symaxis_summary_json(p, a, b, result, given_axis_pairs, given_feature_pairs, quality_json(quality), timings);
  });
  print_verdict(quality.quality);

  console() << p.file_a << " -> " << p.file_b << ": "
            << (from_bim ? "the Blended Intrinsic Maps map is kept" : "the symmetry-axis map is kept")
            << ", confidence " << std::setprecision(3) << result.confidence;
  if (result.blended_intrinsic_map_confidence >= 0)
    console() << " (symmetry axes " << result.symmetry_axis_confidence << ", Blended Intrinsic Maps "
              << result.blended_intrinsic_map_confidence << "; the two maps " << result.map_disagreement
              << " sqrt(area) apart)";
  console() << "\n  work meshes " << num_vertices(a.work_mesh().mesh()) << " / " << num_vertices(b.work_mesh().mesh())
            << " vertices; axes " << a.axes().size() << " / " << b.axes().size() << ", aligned axis " << al.axis_1
            << " with axis " << al.axis_2 << " " << (al.reversed ? "backwards" : "forwards")
            << (al.turned_by_curvature ? " (by the curvature profiles)" : "") << ", cost "
            << std::setprecision(4) << al.cost << "\n"
            << "  axis correspondences " << al.vertex_pairs.size() << ", features " << result.features_1.size()
            << " / " << result.features_2.size() << ", feature correspondences " << result.feature_pairs.size()
            << ", triplets " << result.number_of_triplets << ", blended " << result.blended_work_triplets.size()
            << "\n";
  report_outputs(out_dir,
                 {"map.txt", "p2p.txt", "summary.json", p.coloured_file_a(), p.coloured_file_b(),
                  "map.ply", "axes.ply", "vertex_quality.txt", "quality.ply"},
                 timings);
}

// The symmetry-axis map of `p` from the analyses of its two meshes (`run_map_symaxis()`, `symaxis
// batch`), written to `out_dir`: the reverse map too under --reverse, the quality of each, the exit
// code of the pair (0, 3 or 7)
inline int map_analysed_pair(const Mapped_pair& p, const SAC::Surface_analysis<Mesh>& a,
                             const SAC::Surface_analysis<Mesh>& b, const Arguments& args,
                             const std::filesystem::path& out_dir, const Timings& read_timings,
                             const std::vector<std::pair<std::size_t, std::size_t>>& axis_pairs,
                             const std::vector<std::pair<std::size_t, std::size_t>>& feature_pairs,
                             Progress& progress, Pictures& pictures)
{
  Timings timings = read_timings, reverse_timings;
  for (const auto* s : {&a, &b})
    for (const auto& t : s->timings()) {
      timings.emplace_back((s == &a ? "A: " : "B: ") + t.first, t.second);
      reverse_timings.emplace_back((s == &a ? "B: " : "A: ") + t.first, t.second);
    }
  for (const auto* s : {&a, &b})
    if (s->axes().empty()) {
      console() << "no reflective symmetry axis on " << (s == &a ? p.file_a : p.file_b)
                << ": the symmetry-axis method cannot map it (try --method bim)\n";
      return exit_no_symmetry;
    }
  // the map from `from` to `to`, given pairs as (vertex of from, vertex of to)
  auto correspondence = [&](const SAC::Surface_analysis<Mesh>& from, const SAC::Surface_analysis<Mesh>& to,
                            const std::vector<std::pair<std::size_t, std::size_t>>& given_axis,
                            const std::vector<std::pair<std::size_t, std::size_t>>& given_features) {
    return SAC::find_surface_correspondence(
      from, to,
      SAC::parameters::blended_intrinsic_map_fallback(
        !args.has("no-fallback"),
        SAC::parameters::axis_landmarks(given_axis,
                                        SAC::parameters::given_feature_pairs(given_features, refinement_parameters(args)))));
  };
  progress(axis_pairs.empty() ? "aligning the axes and extrapolating"
                              : "aligning the axes through the given pairs and extrapolating");
  std::optional<SAC::Surface_correspondence<Mesh>> forward;
  try {
    forward.emplace(correspondence(a, b, axis_pairs, feature_pairs));
  } catch (const SAC::No_symmetry_error& e) { // axes that align in fewer than 3 points
    console() << p.file_a << " -> " << p.file_b << ": " << e.what() << " (try --method bim)\n";
    return exit_no_symmetry;
  }
  const SAC::Surface_correspondence<Mesh>& result = *forward;
  timings.insert(timings.end(), result.timings.begin(), result.timings.end());
  std::optional<SAC::Surface_correspondence<Mesh>> reverse;
  if (args.has("reverse")) {
    progress("the reverse map, from " + p.file_b + " to " + p.file_a);
    auto swapped = [](std::vector<std::pair<std::size_t, std::size_t>> pairs) {
      for (auto& q : pairs)
        std::swap(q.first, q.second);
      return pairs;
    };
    try {
      reverse.emplace(correspondence(b, a, swapped(axis_pairs), swapped(feature_pairs)));
    } catch (const SAC::No_symmetry_error& e) {
      console() << p.file_b << " -> " << p.file_a << ": " << e.what() << " (try --method bim)\n";
      return exit_no_symmetry;
    }
    reverse_timings.insert(reverse_timings.end(), reverse->timings.begin(), reverse->timings.end());
  }
  progress("measuring the quality of the map");
  auto quality_of = [&](const SAC::Surface_analysis<Mesh>& from, const SAC::Surface_analysis<Mesh>& to,
                        const SAC::Surface_correspondence<Mesh>& map, const SAC::Surface_correspondence<Mesh>* back) {
    return work_map_quality(from.work_mesh(), from.conformal_surface(), to.work_mesh(), to.conformal_surface(),
                            *map.work_map, back ? &*back->work_map : nullptr, paired_feature_fraction(map),
                            map.alignment.work_vertex_pairs);
  };
  const Map_quality_report quality = quality_of(a, b, result, reverse ? &*reverse : nullptr);
  timings.emplace_back("quality", quality.quality.evaluation_seconds);
  progress("writing");
  write_symaxis_direction(p, a, b, result, axis_pairs.size(), feature_pairs.size(), quality, out_dir, timings,
                          pictures);
  std::optional<Map_quality_report> reverse_quality;
  if (reverse) {
    reverse_quality = quality_of(b, a, *reverse, &result);
    reverse_timings.emplace_back("quality", reverse_quality->quality.evaluation_seconds);
    write_symaxis_direction(p.reversed(), b, a, *reverse, axis_pairs.size(), feature_pairs.size(), *reverse_quality,
                            out_dir / "reverse", reverse_timings, pictures);
  }
  pictures.draw();
  return verdict_exit_code(args, {&quality, reverse_quality ? &*reverse_quality : nullptr});
}

inline int run_map_symaxis(const Mapped_pair& p, const Arguments& args, const std::filesystem::path& out_dir,
                           std::size_t target, const Timings& read_timings, Progress& progress, Pictures& pictures)
{
  // given correspondences in place of stages (landmarks, or the benchmark's stage ablation)
  std::vector<std::pair<std::size_t, std::size_t>> axis_pairs, feature_pairs;
  if (args.has("axis-pairs")) {
    axis_pairs = read_vertex_pairs(args.get("axis-pairs", ""), p.report_a, p.mesh_a, p.report_b, p.mesh_b);
    if (axis_pairs.size() < 3)
      throw SAC::Input_error(args.get("axis-pairs", ""), SAC::Input_problem::unreadable_file,
                             "has " + std::to_string(axis_pairs.size()) + " pairs; the axes need at least 3");
  }
  if (args.has("feature-pairs"))
    feature_pairs = read_vertex_pairs(args.get("feature-pairs", ""), p.report_a, p.mesh_a, p.report_b, p.mesh_b);
  const auto np = SAC::parameters::number_of_work_vertices(target, SAC::parameters::wrap_mode(wrap_mode(args)));
  std::unique_ptr<SAC::Surface_analysis<Mesh>> analysis_a, analysis_b;
  if (args.has("cache")) { // saved analyses, loaded, or computed and saved
    const std::filesystem::path cache = args.get("cache", "");
    progress("analysing " + p.file_a + " and " + p.file_b + " (or loading their analyses from " + cache.string() + ")");
    SAC::run_both([&] { analysis_a = cached_analysis(p.file_a, p.mesh_a, cache, np); },
                  [&] { analysis_b = cached_analysis(p.file_b, p.mesh_b, cache, np); });
  } else {
    progress("analysing " + p.file_a + " and " + p.file_b + ": work meshes, geodesics, flattening, symmetry axes");
    SAC::run_both([&] { analysis_a = std::make_unique<SAC::Surface_analysis<Mesh>>(p.mesh_a, np); },
                  [&] { analysis_b = std::make_unique<SAC::Surface_analysis<Mesh>>(p.mesh_b, np); });
  }
  return map_analysed_pair(p, *analysis_a, *analysis_b, args, out_dir, read_timings, axis_pairs, feature_pairs,
                           progress, pictures);
}

} // namespace map_detail

/// The options of the dense map (`refinement_parameters()`), shared by `map` and `batch`.
inline std::vector<Option> dense_map_options()
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const SAC::Dense_map_settings d;
  return {{"refinement", "N", default_text(d.number_of_refinement_iterations),
           "rounds of refinement of the blended map by geodesic landmarks (0: none)"},
          {"refinement-stiffness", "S", default_text(d.refinement_scale_stiffness),
           "how strongly the refinement holds the local scale of distances at 1 (inf: nearly isometric\n"
           "surfaces; 0.3 for shapes of different proportions)"},
          {"refinement-scale-radius", "R", default_text(d.refinement_scale_radius),
           "radius (fraction of sqrt(area)) over which the refinement averages the local scale (0: scale 1)"},
          {"extremity-refit", "R", default_text(d.extremity_refit_radius),
           "radius (fraction of sqrt(area)) of the disks around feature points refitted before the\n"
           "refinement (0: none)"}};
}

/// The command line of `symaxis map`.
inline const Command_spec& map_spec()
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  static const Command_spec spec = [] {
    Command_spec s{
      "map", "A B", "dense map from A to B, by the symmetry axes (or Blended Intrinsic Maps)",
      {out_option("A_to_B"),
       {"method", "symaxis|bim", "symaxis", "symaxis: the symmetry-axis method (Blended Intrinsic Maps kept instead\n"
                                            "when its confidence is higher); bim: Blended Intrinsic Maps alone"},
       {"reverse", "", "", "also write the map from B to A, in the subfolder reverse/"},
       vertices_option(), wrap_option(), binary_option(), strict_option(),
       {"candidates", "N", default_text(SAC::Blended_intrinsic_map_settings().maximum_number_of_candidate_maps),
        "candidate triplet maps evaluated (--method bim)"},
       {"no-fallback", "", "", "keep the symmetry-axis map, never the Blended Intrinsic Maps one (--method symaxis)"},
       cache_option(),
       {"axis-pairs", "FILE", "", "align the axes through these landmarks: one pair 'i j' of 0-based file vertex\n"
                                  "ids of A and B per line (at least 3; --method symaxis)"},
       {"feature-pairs", "FILE", "", "use these feature pairs, same format, instead of matching features\n"
                                     "(--method symaxis)"},
      },
      2, 2,
      "writes in the output folder: map.txt (per file vertex of A: target vertex, face, three barycentric\n"
      "weights), p2p.txt (the target vertex alone), summary.json (with the map's quality and verdict),\n"
      "A.colored.ply (with the quality per vertex), B.colored.ply (A.source.colored.ply and A.target.colored.ply\n"
      "when both files are named A), map.ply, vertex_quality.txt (per file vertex of A, 1 reliable, 0 not),\n"
      "quality.ply and, for the symmetry-axis method, axes.ply; progress goes to stderr"};
    for (const Option& o : dense_map_options())
      s.options.push_back(o);
    for (const Option& o : picture_options(true))
      s.options.push_back(o);
    return s;
  }();
  return spec;
}

inline int run_map(const std::vector<std::string>& argv)
{
  using namespace map_detail;
  const Arguments args(argv, map_spec());
  for (const char* option : {"no-fallback", "axis-pairs", "feature-pairs", "cache"})
    if (args.has(option) && args.get("method", "symaxis") != "symaxis")
      throw Usage_error(std::string("--") + option + " is an option of --method symaxis");
  Pictures pictures(args); // checks --size, --view and --up before the long steps
  const std::string method = args.get("method", "symaxis");
  if (method != "bim" && method != "symaxis")
    throw Usage_error("unknown --method '" + method + "' (symaxis or bim)");
  if (method == "symaxis" && args.has("candidates"))
    throw Usage_error("--candidates is an option of --method bim");
  const std::string file_a = args.positional()[0], file_b = args.positional()[1];
  const std::size_t target = work_vertex_count(args);
  wrap_mode(args); // validates --wrap before the long steps
  if (method == "bim")
    candidate_maps(args);
  refinement_iterations(args);
  refinement_stiffness(args);
  refinement_scale_radius(args);
  extremity_refit_radius(args);
  const std::filesystem::path out_dir = output_directory(args, default_folder(file_a, file_b));

  Progress progress(args.has("quiet"));
  Timings timings;
  CGAL::Real_timer timer;
  timer.start();
  progress("reading");
  Mesh mesh_a, mesh_b;
  const auto reports = read_two_inputs(file_a, mesh_a, file_b, mesh_b);
  timings.emplace_back("read", timer.time());
  const Mapped_pair pair{file_a, file_b, mesh_a, reports.first, mesh_b, reports.second};
  if (method == "bim")
    return run_map_bim(pair, args, out_dir, target, timings, progress, pictures);
  return run_map_symaxis(pair, args, out_dir, target, timings, progress, pictures);
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_MAP_H
