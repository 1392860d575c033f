// Time of the symmetry-axis method on SCAPE pairs, and what reusing a surface's analysis saves.
//
// usage: benchmark_map [--data DIR] [--runs R] [--threads T]
//   Pair 1: SCAPE mesh000 -> mesh001, from scratch (both analyses, at once, then alignment and
//   extrapolation).
//   Pair 2: mesh000 -> mesh002, from scratch, and with mesh000's analysis reused from pair 1
//   (only mesh002 is analysed): the ratio is what the reuse saves. Its parts are printed too:
//   mesh002's analysis alone and the pairwise stages; the from-scratch run overlaps the two
//   analyses, so the reuse saves at most what the overlap of mesh000's analysis costs.
//   DIR defaults to $SYMAXIS_DATA_DIR, else the folder configured in CMake. Each figure is the
//   median of R runs (default 5); the per-stage times are those of the median run of pair 1.
//   Peak memory is the process's (ru_maxrss) at the end.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/find_surface_correspondence.h>

#include <tbb/global_control.h>

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

static double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int main(int argc, char** argv)
{
  std::string data = std::getenv("SYMAXIS_DATA_DIR") ? std::getenv("SYMAXIS_DATA_DIR") : SYMAXIS_DEFAULT_DATA_DIR;
  int runs = 5, threads = 0;
  for (int i = 1; i < argc; i += 2) {
    std::string o = argv[i];
    if (i + 1 == argc) // an option without its value (or --help)
      o = "";
    if (o == "--data")
      data = argv[i + 1];
    else if (o == "--runs")
      runs = std::max(1, std::atoi(argv[i + 1]));
    else if (o == "--threads")
      threads = std::atoi(argv[i + 1]);
    else {
      std::cerr << "usage: benchmark_map [--data DIR] [--runs R] [--threads T]\n";
      return 1;
    }
  }
  const std::filesystem::path scape = std::filesystem::path(data) / "klf11" / "SCAPE" / "Meshes";
  if (!std::filesystem::exists(scape / "mesh000.off")) {
    std::cout << "benchmark_map: no SCAPE meshes in " << scape.string() << ": nothing to do\n";
    return 0;
  }
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  Mesh m0, m1, m2;
  SAC::read_input((scape / "mesh000.off").string(), m0);
  SAC::read_input((scape / "mesh001.off").string(), m1);
  SAC::read_input((scape / "mesh002.off").string(), m2);

  std::vector<double> first, second, second_fresh, analysis, second_analysis;
  std::vector<std::vector<std::pair<std::string, double>>> stages;
  for (int r = 0; r < runs; ++r) {
    CGAL::Real_timer t;
    t.start();
    // both analyses at once, as find_surface_correspondence(tm1, tm2) and `symaxis map` run them
    std::optional<SAC::Surface_analysis<Mesh>> analysis_0, analysis_1;
    SAC::run_both([&] { analysis_0.emplace(m0); }, [&] { analysis_1.emplace(m1); });
    const SAC::Surface_analysis<Mesh>& a0 = *analysis_0;
    const SAC::Surface_analysis<Mesh>& a1 = *analysis_1;
    analysis.push_back(t.time());
    const SAC::Surface_correspondence<Mesh> c1 = SAC::find_surface_correspondence(a0, a1);
    first.push_back(t.time());
    std::vector<std::pair<std::string, double>> s;
    for (const auto* a : {&a0, &a1})
      for (const auto& x : a->timings())
        s.emplace_back((a == &a0 ? "A: " : "B: ") + x.first, x.second);
    s.insert(s.end(), c1.timings.begin(), c1.timings.end());
    stages.push_back(s);
    t.reset();
    const SAC::Surface_analysis<Mesh> a2(m2);
    second_analysis.push_back(t.time());
    const SAC::Surface_correspondence<Mesh> c2 = SAC::find_surface_correspondence(a0, a2);
    second.push_back(t.time());
    t.reset();
    const SAC::Surface_correspondence<Mesh> c3 = SAC::find_surface_correspondence(m0, m2);
    second_fresh.push_back(t.time());
  }
  std::vector<std::size_t> order(first.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return first[x] < first[y]; });
  std::vector<double> pairwise(second.size());
  for (std::size_t k = 0; k < second.size(); ++k)
    pairwise[k] = second[k] - second_analysis[k];
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  std::cout << std::fixed << std::setprecision(2) << "symmetry-axis method, SCAPE, median of " << runs << " runs"
            << (threads > 0 ? ", " + std::to_string(threads) + " threads" : std::string()) << "\n"
            << "  mesh000 -> mesh001 from scratch: " << median(first) << " s (analyses " << median(analysis)
            << " s)\n"
            << "  mesh000 -> mesh002 from scratch: " << median(second_fresh)
            << " s; with mesh000's analysis reused: " << median(second) << " s (" << std::setprecision(0)
            << 100.0 * (1.0 - median(second) / median(second_fresh)) << "% faster; " << std::setprecision(2)
            << "mesh002's analysis alone " << median(second_analysis) << " s, the pairwise stages "
            << median(pairwise) << " s)\n"
            << std::setprecision(0) << "  peak memory " << double(ru.ru_maxrss) / 1024.0 << " MB\n  stages of the median run:";
  std::cout << std::setprecision(3);
  for (const auto& x : stages[order[order.size() / 2]])
    std::cout << "\n    " << x.first << " " << x.second;
  std::cout << "\n";
  return 0;
}
