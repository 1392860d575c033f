// symaxis batch: the symmetry-axis maps of many pairs of a collection of meshes, each mesh read
// and analysed once, the pairs mapped by several workers at once.

#ifndef SYMAXIS_COMMAND_BATCH_H
#define SYMAXIS_COMMAND_BATCH_H

#include "analysis_cache.h"
#include "command_map.h"
#include "common.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace symaxis {
namespace batch_detail {

namespace SAC = CGAL::Symmetry_axis_correspondence;

// One mesh of the list, read and analysed once for every pair it is in.
struct Batch_mesh
{
  std::string file; // as the list gives it
  std::string name; // the file's name without extension: names the pair folders
  Mesh mesh;
  std::optional<SAC::Input_report> report;
  std::unique_ptr<SAC::Surface_analysis<Mesh>> analysis; // refers to `mesh`: a Batch_mesh never moves
  double read_seconds = 0;
  int exit_code = exit_ok; // of reading or analysing it
  std::string error;
};

struct Batch_pair
{
  std::size_t source, target;
  std::string folder;
  // the outcome
  std::string status; // "ok" or "failed"
  int exit_code = exit_ok;
  std::string error;
  bool reused = false;
  double seconds = 0;
  std::string method, confidence, verdict, score, distortion, coverage;
};

inline std::string trimmed(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
    return std::string();
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The meshes of LIST: one path a line (relative to the current folder), '#' comments and empty
// lines skipped; two files of one name would write the same folders
inline std::vector<std::unique_ptr<Batch_mesh>> read_mesh_list(const std::string& list)
{
  std::ifstream in(list);
  if (!in)
    throw SAC::Input_error(list, SAC::Input_problem::unreadable_file, "cannot be opened");
  std::vector<std::unique_ptr<Batch_mesh>> meshes;
  std::vector<std::size_t> lines;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    line = trimmed(line);
    if (line.empty() || line[0] == '#')
      continue;
    auto m = std::make_unique<Batch_mesh>();
    m->file = line;
    m->name = std::filesystem::path(line).stem().string();
    for (std::size_t k = 0; k < meshes.size(); ++k)
      if (meshes[k]->name == m->name)
        throw SAC::Input_error(list, SAC::Input_problem::unreadable_file,
                               "line " + std::to_string(number) + ": a second mesh named '" + m->name + "' (line " +
                                 std::to_string(lines[k]) + "); the names of the output folders would collide");
    meshes.push_back(std::move(m));
    lines.push_back(number);
  }
  if (meshes.size() < 2)
    throw SAC::Input_error(list, SAC::Input_problem::unreadable_file,
                           "lists " + std::to_string(meshes.size()) + " mesh(es); a batch needs at least 2");
  return meshes;
}

// The mesh that `entry` of a pair list or --pairs template:NAME names: its path as listed, a
// path ending with it, or its name (with or without extension)
inline std::optional<std::size_t> find_mesh(const std::vector<std::unique_ptr<Batch_mesh>>& meshes,
                                            const std::string& entry)
{
  const std::string stem = std::filesystem::path(entry).stem().string();
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const std::string& f = meshes[k]->file;
    if (f == entry || meshes[k]->name == entry ||
        (f.size() > entry.size() && f.compare(f.size() - entry.size(), entry.size(), entry) == 0 &&
         f[f.size() - entry.size() - 1] == '/'))
      return k;
  }
  for (std::size_t k = 0; k < meshes.size(); ++k)
    if (meshes[k]->name == stem)
      return k;
  return std::nullopt;
}

inline std::vector<std::string> fields_of(const std::string& line)
{
  std::vector<std::string> out;
  std::istringstream s(line);
  for (std::string f; s >> f;)
    out.push_back(f);
  return out;
}

// --pairs all | template:NAME | file:PAIRS, as (source, target) indices of `meshes`
inline std::vector<std::pair<std::size_t, std::size_t>>
pairs_of(const std::string& spec, const std::vector<std::unique_ptr<Batch_mesh>>& meshes)
{
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (spec == "all") {
    for (std::size_t i = 0; i < meshes.size(); ++i)
      for (std::size_t j = 0; j < meshes.size(); ++j)
        if (i != j)
          out.emplace_back(i, j);
    return out;
  }
  if (spec.compare(0, 9, "template:") == 0) {
    const std::optional<std::size_t> t = find_mesh(meshes, spec.substr(9));
    if (!t)
      throw Usage_error("--pairs " + spec + ": no mesh of the list is named '" + spec.substr(9) + "'");
    for (std::size_t i = 0; i < meshes.size(); ++i)
      if (i != *t)
        out.emplace_back(i, *t);
    return out;
  }
  if (spec.compare(0, 5, "file:") != 0)
    throw Usage_error("--pairs expects all, template:NAME or file:PAIRS, got '" + spec + "'");
  // a table of pairs: the columns named source and target by a header line (which may start
  // with '#'), or else the first two columns
  const std::string file = spec.substr(5);
  std::ifstream in(file);
  if (!in)
    throw SAC::Input_error(file, SAC::Input_problem::unreadable_file, "cannot be opened");
  std::size_t column_source = 0, column_target = 1;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::string t = trimmed(line);
    const bool comment = !t.empty() && t[0] == '#';
    std::vector<std::string> f = fields_of(comment ? t.substr(1) : t);
    const auto s = std::find(f.begin(), f.end(), "source"), g = std::find(f.begin(), f.end(), "target");
    if (s != f.end() && g != f.end()) { // a header
      column_source = std::size_t(s - f.begin());
      column_target = std::size_t(g - f.begin());
      continue;
    }
    if (t.empty() || comment)
      continue;
    if (f.size() <= std::max(column_source, column_target))
      throw SAC::Input_error(file, SAC::Input_problem::unreadable_file,
                             "line " + std::to_string(number) + " has no source and target columns");
    std::optional<std::size_t> a = find_mesh(meshes, f[column_source]), b = find_mesh(meshes, f[column_target]);
    for (const auto* x : {&a, &b})
      if (!*x)
        throw SAC::Input_error(file, SAC::Input_problem::unreadable_file,
                               "line " + std::to_string(number) + ": '" +
                                 f[x == &a ? column_source : column_target] + "' is no mesh of the list");
    if (*a == *b)
      throw SAC::Input_error(file, SAC::Input_problem::unreadable_file,
                             "line " + std::to_string(number) + " maps '" + f[column_source] + "' to itself");
    out.emplace_back(*a, *b);
  }
  if (out.empty())
    throw SAC::Input_error(file, SAC::Input_problem::unreadable_file, "lists no pair");
  return out;
}

// The raw JSON value of the first `"key":` of `text` (after position `from`), without quotes
inline std::string json_value(const std::string& text, const std::string& key, std::size_t from = 0)
{
  const std::size_t k = text.find("\"" + key + "\":", from);
  if (k == std::string::npos)
    return std::string();
  std::size_t b = text.find_first_not_of(" ", k + key.size() + 3);
  if (b == std::string::npos)
    return std::string();
  if (text[b] == '"')
    return text.substr(b + 1, text.find('"', b + 1) - b - 1);
  const std::size_t e = text.find_first_of(",\n}", b);
  return trimmed(text.substr(b, e - b));
}

// The figures of a pair's summary.json (method kept, confidence, verdict and quality)
inline void read_summary_figures(const std::filesystem::path& summary, Batch_pair& p)
{
  std::ifstream in(summary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  p.method = json_value(text, "method");
  p.confidence = json_value(text, "confidence");
  const std::size_t q = text.find("\"quality\":");
  if (q == std::string::npos)
    return;
  p.verdict = json_value(text, "verdict", q);
  p.score = json_value(text, "score", q);
  p.distortion = json_value(text, "distortion", q);
  p.coverage = json_value(text, "coverage", q);
}

inline std::string csv_field(const std::string& s)
{
  if (s.find_first_of(",\"\n") == std::string::npos)
    return s;
  std::string out = "\"";
  for (char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

inline std::string clock_text(double seconds)
{
  const long s = long(seconds + 0.5);
  std::ostringstream o;
  if (s >= 3600)
    o << s / 3600 << ":" << std::setw(2) << std::setfill('0') << (s / 60) % 60 << ":" << std::setw(2) << s % 60;
  else
    o << s / 60 << ":" << std::setw(2) << std::setfill('0') << s % 60;
  return o.str();
}

// The progress line on stderr: redrawn in place on a terminal, a line per step otherwise
class Progress_bar
{
public:
  Progress_bar(bool quiet, std::string what, std::size_t total)
    : m_quiet(quiet), m_tty(::isatty(2) != 0), m_what(std::move(what)), m_total(total)
  {
    m_clock.start();
  }
  void step(bool failed, const std::string& item)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_done;
    m_failed += failed ? 1 : 0;
    if (m_quiet)
      return;
    const double elapsed = m_clock.time();
    const double left = elapsed / double(m_done) * double(m_total - m_done);
    const std::size_t width = 30, filled = width * m_done / std::max<std::size_t>(1, m_total);
    std::ostringstream line;
    line << "[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << m_done << "/" << m_total
         << " " << m_what << ", " << m_failed << " failed, " << clock_text(left) << " left";
    if (m_tty)
      std::cerr << "\r" << line.str() << (m_done == m_total ? "\n" : "") << std::flush;
    else
      std::cerr << line.str() << "  " << item << (failed ? " (failed)" : "") << "\n";
  }

private:
  bool m_quiet, m_tty;
  std::string m_what;
  std::size_t m_total, m_done = 0, m_failed = 0;
  CGAL::Real_timer m_clock;
  std::mutex m_mutex;
};

// Runs `work(k)` for k in [0, n) on `jobs` workers, each in a task arena of `threads` threads,
// in increasing order of k as workers become free
inline void run_on_workers(std::size_t n, std::size_t jobs, std::size_t threads,
                           const std::function<void(std::size_t)>& work)
{
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    tbb::task_arena arena{int(threads)};
    for (std::size_t k; (k = next.fetch_add(1)) < n;)
      arena.execute([&] { work(k); });
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < std::min(jobs, n); ++j)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool)
    t.join();
}

// `f()`, its exception turned into an exit code and a message
inline int exit_code_of(const std::function<int()>& f, std::string& error)
{
  try {
    return f();
  } catch (const SAC::Input_error& e) {
    error = std::string("error: ") + e.what();
    return exit_bad_input;
  } catch (const Output_error& e) {
    error = std::string("error: ") + e.what();
    return exit_output_error;
  } catch (const std::exception& e) {
    error = std::string("internal error: ") + e.what();
    return exit_internal_error;
  }
}

// A word for a POSIX shell, in single quotes when it needs them
inline std::string shell_word(const std::string& w)
{
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") ==
                      std::string::npos)
    return w;
  std::string out = "'";
  for (char c : w)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string absolute_path(const std::string& p)
{
  return std::filesystem::absolute(p).lexically_normal().string();
}

// `symaxis batch --emit-jobs DIR`: the analyses, the pairs and the table as command lines, one a
// line, with absolute paths so that they run from any folder of a shared file system
inline int emit_jobs(const Arguments& args, const std::vector<std::string>& argv, const std::string& list,
                     const std::vector<std::unique_ptr<Batch_mesh>>& meshes, const std::vector<Batch_pair>& pairs,
                     const std::vector<std::size_t>& to_analyse, const std::vector<std::size_t>& to_map,
                     const std::filesystem::path& out_dir)
{
  if (!args.has("cache"))
    throw Usage_error("--emit-jobs needs --cache DIR: the jobs share their analyses through it");
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe", ec);
  const std::string program = shell_word(ec ? std::string("symaxis") : self.string());
  const std::string cache = shell_word(absolute_path(args.get("cache", "")));
  std::string analysis_options, map_options;
  for (const char* o : {"vertices", "wrap"})
    if (args.has(o))
      analysis_options += std::string(" --") + o + " " + shell_word(args.get(o, ""));
  map_options = analysis_options;
  for (const char* o : {"refinement", "refinement-stiffness", "refinement-scale-radius", "extremity-refit"})
    if (args.has(o))
      map_options += std::string(" --") + o + " " + shell_word(args.get(o, ""));
  for (const char* o : {"no-fallback", "strict", "binary"})
    if (args.has(o))
      map_options += std::string(" --") + o;
  const std::string threads = " --threads " + args.get("threads", "1") + " --quiet";
  const std::filesystem::path dir = args.get("emit-jobs", "");
  create_output_directory(dir);
  write_output_file(dir / "analyses.txt", [&](std::ostream& out) {
    for (std::size_t m : to_analyse)
      out << program << " analyze " << shell_word(absolute_path(meshes[m]->file)) << " --cache " << cache
          << analysis_options << threads << "\n";
  });
  write_output_file(dir / "pairs.txt", [&](std::ostream& out) {
    for (std::size_t k : to_map) {
      const Batch_pair& p = pairs[k];
      out << program << " map " << shell_word(absolute_path(meshes[p.source]->file)) << " "
          << shell_word(absolute_path(meshes[p.target]->file)) << " --cache " << cache << " -o "
          << shell_word(absolute_path((out_dir / p.folder).string())) << map_options << threads << "\n";
    }
  });
  // the table: this batch again, which finds every pair complete (or maps those that failed)
  write_output_file(dir / "table.txt", [&](std::ostream& out) {
    out << "cd " << shell_word(std::filesystem::current_path().string()) << " && " << program << " batch";
    for (std::size_t i = 0; i < argv.size(); ++i) {
      if (argv[i] == "--emit-jobs") {
        ++i;
        continue;
      }
      if (argv[i].compare(0, 12, "--emit-jobs=") == 0)
        continue;
      out << " " << shell_word(argv[i]);
    }
    out << "\n";
  });
  console() << "wrote " << to_analyse.size() << " analyses and " << to_map.size() << " pairs of " << list
            << " as command lines in " << dir.string() << ": run analyses.txt, then pairs.txt, then table.txt\n";
  return exit_ok;
}

} // namespace batch_detail

/// The command line of `symaxis batch`.
inline const Command_spec& batch_spec()
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  static const Command_spec spec = [] {
    Command_spec s{
      "batch", "LIST", "symmetry-axis maps of many pairs of the meshes of LIST, each mesh analysed once",
      {out_option("LIST"),
       {"pairs", "all|template:NAME|file:PAIRS", "all",
        "the pairs: every ordered pair; every mesh to the mesh NAME (its name or path); or the\n"
        "source and target columns of the table PAIRS (named by a header line, else the first two)"},
       {"jobs", "N", "every core", "pairs mapped at once (each on --threads threads)"},
       cache_option(),
       {"emit-jobs", "DIR", "", "map nothing: write the work as command lines for another runner (GNU parallel,\n"
                                "a Slurm array) in DIR/analyses.txt, DIR/pairs.txt, DIR/table.txt (needs --cache)"},
       vertices_option(), wrap_option(), binary_option(), strict_option(),
       {"no-fallback", "", "", "keep the symmetry-axis maps, never the Blended Intrinsic Maps ones"},
      },
      1, 1,
      "LIST has one mesh file a line (paths relative to the current folder; '#' starts a comment).\n"
      "writes DIR/SOURCE_to_TARGET/ with the files of 'symaxis map' for each pair, and DIR/batch.csv:\n"
      "pair, source, target, status (ok or failed), exit_code, error, method, confidence, verdict,\n"
      "score, distortion, coverage, seconds (spent by this run), reused (1: the pair's complete\n"
      "outputs of an earlier run are kept). A pair whose folder holds a summary.json is not mapped\n"
      "again, so that a run ended early and started again maps the rest. --threads is per job\n"
      "(default 1). Exit code 0 when every pair is mapped, 8 when some failed (the others are\n"
      "written); a failed pair never stops the batch"};
    for (const Option& o : dense_map_options())
      s.options.push_back(o);
    return s;
  }();
  return spec;
}

inline int run_batch(const std::vector<std::string>& argv)
{
  using namespace batch_detail;
  Arguments args(argv, batch_spec());
  const std::size_t target = work_vertex_count(args);
  wrap_mode(args);
  map_detail::refinement_iterations(args);
  map_detail::refinement_stiffness(args);
  map_detail::refinement_scale_radius(args);
  map_detail::extremity_refit_radius(args);
  const long jobs_arg = args.get_integer("jobs", long(std::max(1u, std::thread::hardware_concurrency())));
  if (jobs_arg < 1)
    throw Usage_error("--jobs must be at least 1");
  const std::size_t jobs = std::size_t(jobs_arg), threads = std::size_t(args.get_integer("threads", 1));
  // --threads is per job here: the whole batch may use jobs x threads
  args.release_thread_limit();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, jobs * threads);

  const std::string list = args.positional()[0];
  std::vector<std::unique_ptr<Batch_mesh>> meshes = read_mesh_list(list);
  std::vector<Batch_pair> pairs;
  for (const auto& ij : pairs_of(args.get("pairs", "all"), meshes))
    pairs.push_back({ij.first, ij.second, meshes[ij.first]->name + "_to_" + meshes[ij.second]->name, "", 0, "",
                     false, 0, "", "", "", "", "", ""});
  const std::filesystem::path out_dir = output_directory(args, default_folder(list));
  create_output_directory(out_dir);

  // the pairs of an earlier run are kept when complete (summary.json is written last)
  std::vector<bool> needed(meshes.size(), false);
  std::vector<std::size_t> to_map;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Batch_pair& p = pairs[k];
    const std::filesystem::path summary = out_dir / p.folder / "summary.json";
    if (std::filesystem::exists(summary)) {
      p.reused = true;
      p.status = "ok";
      read_summary_figures(summary, p);
      if (args.has("strict") && p.verdict == "failed") {
        p.status = "failed";
        p.exit_code = exit_failed_verdict;
        p.error = "the map's verdict is 'failed'";
      }
    } else {
      to_map.push_back(k);
      needed[p.source] = needed[p.target] = true;
    }
  }
  std::vector<std::size_t> to_analyse;
  for (std::size_t m = 0; m < meshes.size(); ++m)
    if (needed[m])
      to_analyse.push_back(m);
  if (args.has("emit-jobs"))
    return emit_jobs(args, argv, list, meshes, pairs, to_analyse, to_map, out_dir);
  console() << meshes.size() << " meshes, " << pairs.size() << " pairs (" << pairs.size() - to_map.size()
            << " complete from an earlier run), " << jobs << " job(s) of " << threads << " thread(s)\n";

  const bool quiet = args.has("quiet");
  quiet_flag() = true; // the workers' reports would interleave: the progress bar speaks for them
  const auto np = SAC::parameters::number_of_work_vertices(target, SAC::parameters::wrap_mode(wrap_mode(args)));
  {
    Progress_bar bar(quiet, "meshes analysed", to_analyse.size());
    run_on_workers(to_analyse.size(), jobs, threads, [&](std::size_t k) {
      Batch_mesh& m = *meshes[to_analyse[k]];
      m.exit_code = exit_code_of(
        [&] {
          CGAL::Real_timer t;
          t.start();
          m.report.emplace(SAC::read_input(m.file, m.mesh));
          m.read_seconds = t.time();
          if (args.has("cache"))
            m.analysis = cached_analysis(m.file, m.mesh, args.get("cache", ""), np);
          else
            m.analysis = naming_file(m.file, [&] { return std::make_unique<SAC::Surface_analysis<Mesh>>(m.mesh, np); });
          return m.analysis->axes().empty() ? int(exit_no_symmetry) : int(exit_ok);
        },
        m.error);
      if (m.exit_code == exit_no_symmetry)
        m.error = "no reflective symmetry axis on " + m.file;
      bar.step(m.exit_code != exit_ok, m.file);
    });
  }
  {
    Progress_bar bar(quiet, "pairs mapped", to_map.size());
    run_on_workers(to_map.size(), jobs, threads, [&](std::size_t k) {
      Batch_pair& p = pairs[to_map[k]];
      const Batch_mesh &a = *meshes[p.source], &b = *meshes[p.target];
      CGAL::Real_timer t;
      t.start();
      if (a.exit_code != exit_ok || b.exit_code != exit_ok) {
        const Batch_mesh& bad = a.exit_code != exit_ok ? a : b;
        p.exit_code = bad.exit_code;
        p.error = bad.error;
      } else {
        p.exit_code = exit_code_of(
          [&] {
            const Mapped_pair mp{a.file, b.file, a.mesh, *a.report, b.mesh, *b.report};
            map_detail::Progress silent(true);
            Pictures no_pictures(args);
            return map_detail::map_analysed_pair(mp, *a.analysis, *b.analysis, args, out_dir / p.folder,
                                                 {{"read", a.read_seconds + b.read_seconds}}, {}, {}, silent,
                                                 no_pictures);
          },
          p.error);
        if (p.exit_code == exit_failed_verdict)
          p.error = "the map's verdict is 'failed'";
        else if (p.exit_code == exit_no_symmetry)
          p.error = "the symmetry axes do not align";
        const std::filesystem::path summary = out_dir / p.folder / "summary.json";
        if (std::filesystem::exists(summary))
          read_summary_figures(summary, p);
      }
      p.status = p.exit_code == exit_ok ? "ok" : "failed";
      p.seconds = t.time();
      bar.step(p.exit_code != exit_ok, p.folder);
    });
  }
  quiet_flag() = quiet;

  std::size_t failed = 0;
  write_output_file(out_dir / "batch.csv", [&](std::ostream& csv) {
    csv << "pair,source,target,status,exit_code,error,method,confidence,verdict,score,distortion,coverage,seconds,"
           "reused\n";
    for (const Batch_pair& p : pairs) {
      failed += p.status == "ok" ? 0 : 1;
      csv << csv_field(p.folder) << "," << csv_field(meshes[p.source]->file) << ","
          << csv_field(meshes[p.target]->file) << "," << p.status << "," << p.exit_code << "," << csv_field(p.error)
          << "," << csv_field(p.method) << "," << p.confidence << "," << p.verdict << "," << p.score << ","
          << p.distortion << "," << p.coverage << "," << std::fixed << std::setprecision(3) << p.seconds
          << std::defaultfloat << "," << (p.reused ? 1 : 0) << "\n";
    }
  });
  console() << pairs.size() - failed << " of " << pairs.size() << " pairs mapped";
  if (failed > 0)
    console() << ", " << failed << " failed";
  console() << "; the table of the pairs: " << (out_dir / "batch.csv").string() << "\n";
  return failed == 0 ? exit_ok : exit_failed_pairs;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_BATCH_H
