// Genus-zero wrap of soups: the package's shrink-wrap against CGAL's alpha_wrap_3.
//
//   benchmark_wrap [--runs N] FILE...   one line per model and method: vertices, V-E+F, genus,
//                            validity, one-sided Hausdorff distance from the input's samples to
//                            the wrap (% of the bounding-box diagonal) and time; then the method
//                            kept and the time of each step.
//   benchmark_wrap [--runs N] --soup100k   a generated soup of 100,000 triangles (80
//                            overlapping geodesic spheres along a helix): wrap time and fit, the
//                            time to locate its vertices on the wrap and to carry values back
//                            (Work_mesh).
// With --runs N (default 1) every wrap is built N times (the results are deterministic) and
// every time printed is the median of the N runs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>
#include <algorithm>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/wrap_genus_zero.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>
#include <filesystem>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace SAC = CGAL::Symmetry_axis_correspondence;

// geodesic spheres of 1,280 triangles overlapping along a helix, 100,000 triangles in all (the
// 79th sphere is cut short: an open component)
Mesh soup100k()
{
  Mesh m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p0 = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f0 = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                                {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                                {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < 3; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p0.push_back({(p0[a][0] + p0[b][0]) / 2, (p0[a][1] + p0[b][1]) / 2, (p0[a][2] + p0[b][2]) / 2});
      return mid[key] = p0.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> f1;
    for (const auto& f : f0) {
      const std::size_t a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      f1.push_back({f[0], a, c});
      f1.push_back({f[1], b, a});
      f1.push_back({f[2], c, b});
      f1.push_back({a, b, c});
    }
    f0.swap(f1);
  }
  std::size_t total = 0;
  for (int s = 0; s < 80 && total < 100000; ++s) {
    const double u = 0.25 * s;
    const double cx = 3.0 * std::cos(u), cy = 3.0 * std::sin(u), cz = 0.15 * s;
    std::vector<Mesh::Vertex_index> v;
    for (const auto& q : p0) {
      const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      v.push_back(m.add_vertex(K::Point_3(cx + q[0] / n, cy + q[1] / n, cz + q[2] / n)));
    }
    for (const auto& f : f0) {
      if (total == 100000)
        break;
      m.add_face(v[f[0]], v[f[1]], v[f[2]]);
      ++total;
    }
  }
  return m;
}

double median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// the report of the last of `runs`, with every time replaced by the median over the runs
// (the runs build the same wraps, with the same candidates and steps)
SAC::Wrap_report median_report(const std::vector<SAC::Wrap_report>& runs)
{
  SAC::Wrap_report w = runs.back();
  std::vector<double> v;
  for (const auto& r : runs)
    v.push_back(r.seconds);
  w.seconds = median(v);
  for (std::size_t c = 0; c < w.candidates.size(); ++c) {
    v.clear();
    for (const auto& r : runs)
      if (c < r.candidates.size())
        v.push_back(r.candidates[c].seconds);
    w.candidates[c].seconds = median(v);
  }
  for (std::size_t t = 0; t < w.timings.size(); ++t) {
    v.clear();
    for (const auto& r : runs)
      if (t < r.timings.size())
        v.push_back(r.timings[t].second);
    w.timings[t].second = median(v);
  }
  return w;
}

int main(int argc, char** argv)
{
  int runs = 1;
  int first = 1;
  if (argc >= 2 && std::string(argv[1]) == "--runs") {
    runs = argc >= 3 ? std::atoi(argv[2]) : 0;
    first = 3;
    if (runs < 1) {
      std::cerr << "usage: benchmark_wrap [--runs N] FILE... | benchmark_wrap [--runs N] --soup100k\n";
      return 1;
    }
  }
  if (argc == first + 1 && std::string(argv[first]) == "--soup100k") {
    const Mesh input = soup100k();
    std::vector<SAC::Wrap_report> reports;
    std::vector<double> totals, locates, carries;
    std::size_t carried_size = 0;
    for (int run = 0; run < runs; ++run) {
      CGAL::Real_timer timer;
      timer.start();
      const SAC::Work_mesh<Mesh> work(input);
      totals.push_back(timer.time());
      reports.push_back(work.wrap_report());
      double locate = 0;
      for (const auto& t : work.timings())
        if (t.first == "locate")
          locate = t.second;
      locates.push_back(locate);
      std::vector<std::array<double, 3>> values;
      for (auto v : work.mesh().vertices())
        values.push_back({work.mesh().point(v).x(), work.mesh().point(v).y(), work.mesh().point(v).z()});
      timer.reset();
      const auto carried = work.carry_to_input(values);
      carries.push_back(timer.time());
      carried_size = carried.size();
      if (runs > 1)
        std::printf("run %d: wrap %.2f s, work mesh %.2f s, carrying back %.3f s\n", run + 1,
                    reports.back().seconds, totals.back(), carries.back());
    }
    const SAC::Wrap_report w = median_report(reports);
    std::printf("soup of %zu triangles, %zu vertices: wrap (%s) %zu vertices, genus %d, fit %.3f%% "
                "of the diagonal (%.3f%% outside the %.2f%% enclosed samples) in %.2f s; work mesh "
                "%.2f s in all, locating the input on the wrap and back %.2f s, carrying values "
                "back to the %zu input vertices %.3f s%s\n",
                std::size_t(num_faces(input)), std::size_t(num_vertices(input)), SAC::to_string(w.method),
                w.number_of_vertices, w.genus, 100.0 * w.relative_distance(),
                100.0 * w.visible_distance / w.bounding_box_diagonal, 100.0 * w.enclosed_fraction,
                w.seconds, median(totals), median(locates), carried_size, median(carries),
                runs > 1 ? " (medians)" : "");
    for (const auto& t : w.timings)
      std::printf("  %-32s %8.2f s\n", t.first.c_str(), t.second);
    return 0;
  }
  if (argc <= first || std::string(argv[first]).compare(0, 2, "--") == 0) {
    std::cerr << "usage: benchmark_wrap [--runs N] FILE... | benchmark_wrap [--runs N] --soup100k\n";
    return 1;
  }
  std::printf("%-18s %9s %-11s %7s %5s %5s %6s %9s %8s\n", "model", "triangles", "method",
              "vertices", "chi", "genus", "valid", "fit %diag", runs > 1 ? "median s" : "time s");
  for (int a = first; a < argc; ++a) {
    Mesh input;
    SAC::Input_report r;
    try {
      r = SAC::read_input(argv[a], input);
    } catch (const SAC::Input_error& e) {
      std::cerr << "benchmark_wrap: " << e.what() << "\n";
      return 2;
    }
    std::vector<SAC::Wrap_report> reports;
    for (int run = 0; run < runs; ++run) {
      Mesh wrap;
      reports.push_back(SAC::wrap_genus_zero(input, wrap));
    }
    const SAC::Wrap_report w = median_report(reports);
    const std::string name = std::filesystem::path(argv[a]).stem().string();
    for (const auto& c : w.candidates)
      std::printf("%-18s %9zu %-11s %7zu %5ld %5d %6s %9.3f %8.2f\n", name.c_str(),
                  r.classification.number_of_faces, SAC::to_string(c.method), c.number_of_vertices,
                  c.euler_characteristic, c.genus, c.valid ? "yes" : "no",
                  100.0 * c.distance / w.bounding_box_diagonal, c.seconds);
    std::printf("%-18s kept %s: %zu vertices, genus %d, fit %.3f%% of the diagonal (%.3f%% outside "
                "the %.2f%% enclosed samples), %.2f s in all\n",
                name.c_str(), SAC::to_string(w.method), w.number_of_vertices, w.genus,
                100.0 * w.relative_distance(), 100.0 * w.visible_distance / w.bounding_box_diagonal,
                100.0 * w.enclosed_fraction, w.seconds);
    for (const auto& t : w.timings)
      std::printf("%-18s   %-32s %8.2f s\n", name.c_str(), t.first.c_str(), t.second);
    std::fflush(stdout);
  }
  return 0;
}
