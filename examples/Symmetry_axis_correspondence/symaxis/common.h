// Shared pieces of the symaxis subcommands: types, exit codes, argument parsing and the options
// that several subcommands share (--threads on every one; --vertices, --out, --wrap), each
// default taken from the library's settings structs.
#ifndef SYMAXIS_COMMON_H
#define SYMAXIS_COMMON_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/Symmetry_axis_correspondence/run_both.h>
#include <CGAL/wrap_genus_zero.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace symaxis {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// Exit codes of every subcommand (a contract: see README.md).
enum Exit_code {
  exit_ok = 0,          ///< success
  exit_usage = 1,       ///< bad command line
  exit_bad_input = 2,   ///< the input cannot be used (message on stderr)
  exit_no_symmetry = 3, ///< the surface has no reflective symmetry (axes, map)
  exit_internal_error = 4, ///< a failure of the program itself (please report it)
  exit_no_picture = 5      ///< a picture could not be drawn (f3d or xvfb missing); other outputs are written
};

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Command-line arguments: positional ones, and options "--name value" or "--flag".
///
/// Every subcommand accepts `--threads N` besides its own options: N >= 1 limits the threads
/// of TBB (`tbb::global_control`, `max_allowed_parallelism`) for as long as the `Arguments`
/// object lives, which is the whole run of the subcommand that parsed it. The results do not
/// depend on it.
class Arguments
{
public:
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& flags,
            std::vector<std::string> options)
  {
    options.push_back("threads");
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
        const std::string name = a.substr(2);
        if (std::find(flags.begin(), flags.end(), name) != flags.end())
          m_values[name] = "1";
        else if (std::find(options.begin(), options.end(), name) != options.end()) {
          if (i + 1 >= args.size())
            throw Usage_error("option --" + name + " needs a value");
          m_values[name] = args[++i];
        } else
          throw Usage_error("unknown option " + a);
      } else
        m_positional.push_back(a);
    }
    if (has("threads")) {
      const long n = get_integer("threads", 0);
      if (n < 1)
        throw Usage_error("--threads must be at least 1");
      m_thread_limit = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                             std::size_t(n));
    }
  }
  const std::vector<std::string>& positional() const { return m_positional; }
  bool has(const std::string& name) const { return m_values.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback) const
  {
    auto it = m_values.find(name);
    return it == m_values.end() ? fallback : it->second;
  }
  long get_integer(const std::string& name, long fallback) const
  {
    if (!has(name))
      return fallback;
    const std::string v = get(name, "");
    char* end = nullptr;
    const long x = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0')
      throw Usage_error("--" + name + " expects an integer, got '" + v + "'");
    return x;
  }

private:
  std::vector<std::string> m_positional;
  std::map<std::string, std::string> m_values;
  std::shared_ptr<tbb::global_control> m_thread_limit; // --threads, for the object's lifetime
};

/// --NAME X: a finite number >= 0, `fallback` when the option is not given
inline double non_negative_option(const Arguments& args, const std::string& name, double fallback)
{
  if (!args.has(name))
    return fallback;
  const std::string text = args.get(name, "");
  char* end = nullptr;
  const double r = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(r >= 0.0) || !std::isfinite(r))
    throw Usage_error("--" + name + " expects a number >= 0, not '" + text + "'");
  return r;
}

/// --NAME X: a number > 0, `fallback` when the option is not given
inline double positive_option(const Arguments& args, const std::string& name, double fallback)
{
  if (!args.has(name))
    return fallback;
  const double r = std::atof(args.get(name, "").c_str());
  if (!(r > 0))
    throw Usage_error("--" + name + " expects a positive number");
  return r;
}

/// The value of --vertices N, the vertex count of the work meshes (N >= 4; default
/// `Work_mesh_settings::number_of_work_vertices`).
inline std::size_t work_vertex_count(const Arguments& args)
{
  const long n = args.get_integer(
    "vertices", long(CGAL::Symmetry_axis_correspondence::Work_mesh_settings().number_of_work_vertices));
  if (n < 4)
    throw Usage_error("--vertices must be at least 4");
  return std::size_t(n);
}

/// The value of --wrap always|auto|never: when the work mesh is the genus-zero wrap of the input
/// (default `Work_mesh_settings::wrap_mode`, auto).
inline CGAL::Symmetry_axis_correspondence::Wrap_mode wrap_mode(const Arguments& args)
{
  using CGAL::Symmetry_axis_correspondence::Wrap_mode;
  if (!args.has("wrap"))
    return CGAL::Symmetry_axis_correspondence::Work_mesh_settings().wrap_mode;
  const std::string v = args.get("wrap", "");
  if (v == "auto")
    return Wrap_mode::automatic;
  if (v == "always")
    return Wrap_mode::always;
  if (v == "never")
    return Wrap_mode::never;
  throw Usage_error("--wrap expects always, auto or never, got '" + v + "'");
}

/// The value of --out DIR, the folder of the output files, `fallback` when it is not given.
inline std::filesystem::path output_directory(const Arguments& args, const std::string& fallback)
{
  return args.get("out", fallback);
}

/// Reads two input files at once (`read_input()` on each, on two threads). A bad first file is
/// reported before a bad second one, as when they are read one after the other.
template <class Mesh>
std::pair<CGAL::Symmetry_axis_correspondence::Input_report, CGAL::Symmetry_axis_correspondence::Input_report>
read_two_inputs(const std::string& file_a, Mesh& mesh_a, const std::string& file_b, Mesh& mesh_b)
{
  using CGAL::Symmetry_axis_correspondence::Input_report;
  std::optional<Input_report> a, b;
  CGAL::Symmetry_axis_correspondence::run_both([&] { a = CGAL::Symmetry_axis_correspondence::read_input(file_a, mesh_a); },
           [&] { b = CGAL::Symmetry_axis_correspondence::read_input(file_b, mesh_b); });
  return {std::move(*a), std::move(*b)};
}

} // namespace symaxis

#endif // SYMAXIS_COMMON_H
