// Time of the axis descriptors and of the cyclic-DTW alignment for K = 1..5 axes per mesh and
// N = 100, 200, 400 samples per axis (the paper: 5 s per pair at K ~ 3, N = 200).
//
// usage: benchmark_alignment [--data DIR] [--runs R] [--threads T]
//   Meshes: SCAPE mesh000 and mesh001 from DIR (default $SYMAXIS_DATA_DIR, else the folder
//   configured in CMake), or, without data, a generated mirror-symmetric shape at two
//   tessellations. The per-mesh stages (work mesh, axes, heat factorisation, 256 farthest-point
//   samples) are done once and reported; K axes are K copies of the first axis, each starting at
//   a different point (the cost of an alignment does not depend on what the axes are).
//   Each figure is the median of R runs (default 5).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/align_symmetry_axes.h>
#include <CGAL/extract_symmetry_axes.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef SAC::Symmetry_axis<Point> Axis;

namespace {

// A star-shaped mirror-symmetric test surface: icosphere with limb-like Gaussian bumps.
Mesh mirror_shape(int levels)
{
  Mesh m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0},   {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t},   {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1},   {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p.push_back({(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2});
      mid.emplace(key, p.size() - 1);
      return p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for (const auto& tr : f) {
      const std::size_t a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      g.push_back({tr[0], a, c});
      g.push_back({tr[1], b, a});
      g.push_back({tr[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  // bumps symmetric about x = 0: (centre, height, width)
  const std::vector<std::array<double, 5>> bumps = {{0.6, 0.5, -0.6, 0.8, 0.25}, {-0.6, 0.5, -0.6, 0.8, 0.25},
                                                    {0.5, -0.7, -0.5, 0.6, 0.2}, {-0.5, -0.7, -0.5, 0.6, 0.2},
                                                    {0.0, 0.9, 0.4, 0.5, 0.3},   {0.0, -0.8, 0.6, 0.3, 0.2}};
  std::vector<Mesh::Vertex_index> v;
  for (const auto& q : p) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    const double u[3] = {q[0] / n, q[1] / n, q[2] / n};
    double r = 1;
    for (const auto& b : bumps) {
      const double c = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      const double d2 = (u[0] - b[0] / c) * (u[0] - b[0] / c) + (u[1] - b[1] / c) * (u[1] - b[1] / c) +
                        (u[2] - b[2] / c) * (u[2] - b[2] / c);
      r += b[3] * std::exp(-d2 / (2 * b[4] * b[4]));
    }
    v.push_back(m.add_vertex(Point(1.2 * r * u[0], r * u[1], 0.8 * r * u[2])));
  }
  for (const auto& tr : f)
    m.add_face(v[tr[0]], v[tr[1]], v[tr[2]]);
  return m;
}

struct Prepared
{
  Mesh input;
  std::unique_ptr<SAC::Work_mesh<Mesh>> work;
  std::vector<Axis> axes;
  std::unique_ptr<SAC::Geodesic_distance_solver<Mesh>> solver;
  SAC::Geodesic_samples samples;
  double seconds = 0;
};

std::unique_ptr<Prepared> prepare(Mesh m)
{
  auto p = std::make_unique<Prepared>();
  CGAL::Real_timer t;
  t.start();
  p->input = std::move(m);
  p->work = std::make_unique<SAC::Work_mesh<Mesh>>(p->input, SAC::parameters::allow_higher_genus(true));
  SAC::extract_symmetry_axes(*p->work, std::back_inserter(p->axes));
  if (p->axes.empty())
    SAC::extract_symmetry_axes(*p->work, std::back_inserter(p->axes), SAC::parameters::symmetry_threshold(0.03));
  p->solver = std::make_unique<SAC::Geodesic_distance_solver<Mesh>>(p->work->mesh());
  p->samples = SAC::compute_farthest_point_samples(*p->solver);
  p->seconds = t.time();
  return p;
}

// K copies of the first axis, copy k starting k/K of the way along it.
std::vector<Axis> copies(const Axis& a, std::size_t k_axes)
{
  std::vector<Axis> out;
  for (std::size_t k = 0; k < k_axes; ++k) {
    Axis c = a;
    const std::size_t shift = k * a.loop.size() / k_axes;
    std::rotate(c.loop.begin(), c.loop.begin() + shift, c.loop.end());
    std::rotate(c.polyline.begin(), c.polyline.begin() + shift, c.polyline.end());
    out.push_back(std::move(c));
  }
  return out;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv)
{
  std::filesystem::path data;
  if (const char* env = std::getenv("SYMAXIS_DATA_DIR"))
    data = env;
  else
    data = SYMAXIS_DEFAULT_DATA_DIR;
  int runs = 5, threads = 0;
  for (int i = 1; i < argc; i += 2) {
    std::string a = argv[i];
    if (i + 1 == argc) // an option without its value (or --help)
      a = "";
    if (a == "--data")
      data = argv[i + 1];
    else if (a == "--runs")
      runs = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--threads")
      threads = std::max(1, std::atoi(argv[i + 1]));
    else {
      std::cerr << "usage: benchmark_alignment [--data DIR] [--runs R] [--threads T]\n";
      return 1;
    }
  }
  std::unique_ptr<tbb::global_control> control;
  if (threads > 0)
    control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

  std::string name_a = "generated mirror shape (10242 vertices)", name_b = "the same, 2562 vertices remeshed";
  std::unique_ptr<Prepared> a, b;
  const std::filesystem::path fa = data / "klf11/SCAPE/Meshes/mesh000.off", fb = data / "klf11/SCAPE/Meshes/mesh001.off";
  if (std::filesystem::exists(fa) && std::filesystem::exists(fb)) {
    Mesh ma, mb;
    SAC::read_input(fa.string(), ma);
    SAC::read_input(fb.string(), mb);
    name_a = "SCAPE mesh000";
    name_b = "SCAPE mesh001";
    a = prepare(std::move(ma));
    b = prepare(std::move(mb));
  } else {
    a = prepare(mirror_shape(5));
    b = prepare(mirror_shape(4));
  }
  if (a->axes.empty() || b->axes.empty()) {
    std::cerr << "benchmark_alignment: no axis found\n";
    return 2;
  }
  std::cout << "meshes: " << name_a << " (" << num_vertices(a->work->mesh()) << " work vertices), " << name_b << " ("
            << num_vertices(b->work->mesh()) << " work vertices); threads "
            << (threads > 0 ? std::to_string(threads) : std::string("default")) << ", median of " << runs << " runs\n";
  std::cout << "per-mesh stages (work mesh, axes, heat factorisation, 256 FPS), not in the figures below: "
            << std::fixed << std::setprecision(2) << a->seconds << " s and " << b->seconds << " s\n\n";
  std::cout << "| K axes per mesh | N samples | descriptors, both meshes (s) | alignment (s) | total (s) |"
               " alignment, every start (s) | ratio | warping (s) | warping, every start (s) | ratio |\n"
            << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t n : {100, 200, 400})
    for (std::size_t k = 1; k <= 5; ++k) {
      const std::vector<Axis> ka = copies(a->axes.front(), k), kb = copies(b->axes.front(), k);
      std::vector<double> td, ta, tt, te, tw, twe;
      // the "warping" step of an alignment's timings: the search of the start points alone
      auto warping = [](const SAC::Axis_alignment& x) {
        for (const auto& st : x.timings)
          if (st.first == "warping")
            return st.second;
        return 0.0;
      };
      for (int r = 0; r < runs; ++r) {
        CGAL::Real_timer t;
        t.start();
        const auto np = SAC::parameters::number_of_axis_samples(n);
        const auto da = SAC::compute_axis_descriptors(a->work->mesh(), ka, a->samples, np);
        const auto db = SAC::compute_axis_descriptors(b->work->mesh(), kb, b->samples, np);
        const double t1 = t.time();
        const SAC::Axis_alignment al = SAC::align_symmetry_axes(da, db);
        const double t2 = t.time();
        const SAC::Axis_alignment every =
          SAC::align_symmetry_axes(da, db, SAC::parameters::cyclic_alignment(SAC::Cyclic_alignment::every_start));
        const double t3 = t.time();
        td.push_back(t1);
        ta.push_back(t2 - t1);
        tt.push_back(t2);
        te.push_back(t3 - t2);
        tw.push_back(warping(al));
        twe.push_back(warping(every));
        if (al.sample_pairs.empty())
          std::cerr << "warning: empty alignment\n";
        if (every.cost != al.cost || every.start != al.start)
          std::cerr << "warning: the two searches of the start points disagree\n";
      }
      std::cout << "| " << k << " | " << n << " | " << std::setprecision(4) << median(td) << " | " << median(ta)
                << " | " << median(tt) << " | " << median(te) << " | " << std::setprecision(2)
                << median(te) / median(ta) << " | " << std::setprecision(4) << median(tw) << " | " << median(twe)
                << " | " << std::setprecision(2) << median(twe) / median(tw) << " |\n";
    }
  return 0;
}
