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
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace symaxis {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// Exit codes of every subcommand (a contract: listed by `symaxis --help` and in the manual).
enum Exit_code {
  exit_ok = 0,             ///< success
  exit_usage = 1,          ///< bad command line
  exit_bad_input = 2,      ///< the input cannot be used (message on stderr)
  exit_no_symmetry = 3,    ///< the surface has no reflective symmetry (axes, map)
  exit_internal_error = 4, ///< a failure of the program itself (please report it)
  exit_no_picture = 5,     ///< a picture could not be drawn (f3d or xvfb missing); other outputs are written
  exit_output_error = 6,   ///< an output file or folder could not be written
  exit_failed_verdict = 7, ///< a `failed` map verdict under --strict (map, quality)
  exit_failed_pairs = 8    ///< a batch in which some pairs failed (the others are written)
};

/// The text of the exit codes, as `symaxis --help` prints it.
inline const char* exit_code_help()
{
  return "exit codes: 0 success, 1 bad command line, 2 bad input, 3 no reflective symmetry,\n"
         "            4 internal error (a bug: please report it), 5 a picture could not be drawn,\n"
         "            6 an output could not be written, 7 a failed map verdict under --strict (map,\n"
         "            quality), 8 a batch in which some pairs failed (batch)\n";
}

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// An output file or folder cannot be written (exit code 6).
struct Output_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// One option of a subcommand, as `symaxis CMD --help` lists it.
struct Option
{
  std::string name;          ///< long name, without "--"
  std::string value;         ///< placeholder of the value ("N", "DIR"); empty for a flag
  std::string default_value; ///< shown as "(default: ...)"; empty when there is none
  std::string help;          ///< what it does, one or two lines
  char short_name = 0;       ///< 'o' for -o; 0 for none
  int arity = 1;             ///< number of values that follow (ignored for a flag)
};

/// A subcommand's command line: its positional arguments and options.
struct Command_spec
{
  std::string name;        ///< "map"
  std::string positional;  ///< "A B"
  std::string summary;     ///< one line
  std::vector<Option> options;
  std::size_t minimum_positional = 0, maximum_positional = 0;
  std::string details;     ///< extra paragraphs of `--help`, may be empty
};

/// `--help` (or `-h`) was given: the caller prints the command's help and exits 0.
struct Help_request
{
  const Command_spec* spec;
};

/// A number in the shortest text that reads back the same (for the defaults shown by --help).
inline std::string default_text(double x)
{
  if (std::isinf(x))
    return x > 0 ? "inf" : "-inf";
  for (int precision = 6; precision <= 17; ++precision) {
    std::ostringstream s;
    s << std::setprecision(precision) << x;
    if (std::strtod(s.str().c_str(), nullptr) == x)
      return s.str();
  }
  return std::to_string(x);
}
inline std::string default_text(std::size_t n) { return std::to_string(n); }
inline std::string default_text(int n) { return std::to_string(n); }

/// The options every subcommand takes besides its own.
inline std::vector<Option> common_options()
{
  return {{"threads", "N", "every core", "at most N threads; the results do not depend on it"},
          {"quiet", "", "", "print nothing but errors", 'q'},
          {"help", "", "", "print this help and exit", 'h'}};
}

/// The help of one subcommand: usage, options with their defaults, details.
inline void print_command_help(std::ostream& out, const Command_spec& spec)
{
  out << "usage: symaxis " << spec.name << " " << spec.positional << " [options]\n\n" << spec.summary << "\n\noptions:\n";
  std::vector<Option> all = spec.options;
  for (const Option& o : common_options())
    all.push_back(o);
  std::vector<std::string> left;
  std::size_t width = 0;
  for (const Option& o : all) {
    std::string l = o.short_name ? std::string("-") + o.short_name + ", " : std::string("    ");
    l += "--" + o.name;
    for (int k = 0; k < (o.value.empty() ? 0 : o.arity); ++k)
      l += " " + (o.arity > 1 ? o.value + std::to_string(k + 1) : o.value);
    width = std::max(width, l.size());
    left.push_back(l);
  }
  // the help column, words wrapped at 100 characters
  const std::size_t column = width + 4, line_width = std::max<std::size_t>(column + 40, 100);
  for (std::size_t k = 0; k < all.size(); ++k) {
    std::string help = all[k].help;
    std::replace(help.begin(), help.end(), '\n', ' ');
    if (!all[k].default_value.empty())
      help += " (default: " + all[k].default_value + ")";
    out << "  " << left[k] << std::string(width - left[k].size() + 2, ' ');
    std::istringstream words(help);
    std::size_t at = column;
    bool first = true;
    for (std::string w; words >> w; first = false) {
      if (!first && at + 1 + w.size() > line_width) {
        out << "\n" << std::string(column, ' ');
        at = column;
      } else if (!first) {
        out << ' ';
        ++at;
      }
      out << w;
      at += w.size();
    }
    out << "\n";
  }
  if (!spec.details.empty())
    out << "\n" << spec.details << "\n";
}

/// Whether --quiet was given to the running subcommand.
inline bool& quiet_flag()
{
  static bool quiet = false;
  return quiet;
}

/// Whether --binary (binary PLY outputs) was given to the running subcommand.
inline bool& binary_ply_flag()
{
  static bool binary = false;
  return binary;
}

/// The stream of a subcommand's report: std::cout, or nothing under --quiet.
inline std::ostream& console()
{
  static std::ostream null_stream(nullptr);
  return quiet_flag() ? null_stream : std::cout;
}

/// Command-line arguments of one subcommand, parsed against its `Command_spec`: positional ones,
/// and options `--name value`, `--name=value`, `-x value`, `--flag` or `-x`.
///
/// Every subcommand accepts the `common_options()` besides its own: `--threads N` (N >= 1) limits
/// the threads of TBB (`tbb::global_control`, `max_allowed_parallelism`) for as long as the
/// `Arguments` object lives, which is the whole run of the subcommand that parsed it; the results
/// do not depend on it. `--quiet` silences `console()`. `--help` throws `Help_request`.
class Arguments
{
public:
  Arguments(const std::vector<std::string>& args, const Command_spec& spec)
  {
    std::vector<Option> all = spec.options;
    for (const Option& o : common_options())
      all.push_back(o);
    auto find = [&](const std::string& name, char short_name) -> const Option* {
      for (const Option& o : all)
        if ((!name.empty() && o.name == name) || (short_name && o.short_name == short_name))
          return &o;
      return nullptr;
    };
    bool options_ended = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      const bool is_long = a.size() > 2 && a.compare(0, 2, "--") == 0;
      const bool is_short = !is_long && a.size() == 2 && a[0] == '-' && a[1] != '-';
      if (options_ended || (!is_long && !is_short)) {
        if (a == "--" && !options_ended)
          options_ended = true;
        else
          m_positional.push_back(a);
        continue;
      }
      std::string name = is_long ? a.substr(2) : std::string();
      std::optional<std::string> inline_value;
      if (is_long && name.find('=') != std::string::npos) {
        inline_value = name.substr(name.find('=') + 1);
        name = name.substr(0, name.find('='));
      }
      const Option* o = find(name, is_short ? a[1] : 0);
      if (o == nullptr)
        throw Usage_error("unknown option " + (is_long ? "--" + name : a) + " (see symaxis " + spec.name +
                          " --help)");
      if (o->name == "help")
        throw Help_request{&spec};
      std::vector<std::string>& values = m_values[o->name];
      values.clear();
      if (o->value.empty()) {
        if (inline_value)
          throw Usage_error("option --" + o->name + " takes no value");
        values.push_back("1");
        continue;
      }
      if (inline_value) {
        if (o->arity != 1)
          throw Usage_error("option --" + o->name + " needs " + std::to_string(o->arity) + " values");
        values.push_back(*inline_value);
        continue;
      }
      if (i + std::size_t(o->arity) >= args.size())
        throw Usage_error("option --" + o->name +
                          (o->arity == 1 ? std::string(" needs a value") : " needs " + std::to_string(o->arity) + " values"));
      for (int k = 0; k < o->arity; ++k)
        values.push_back(args[++i]);
    }
    if (m_positional.size() < spec.minimum_positional || m_positional.size() > spec.maximum_positional)
      throw Usage_error("usage: symaxis " + spec.name + " " + spec.positional + " [options] (see symaxis " +
                        spec.name + " --help)");
    quiet_flag() = has("quiet");
    binary_ply_flag() = has("binary");
    if (has("threads")) {
      const long n = get_integer("threads", 0);
      if (n < 1)
        throw Usage_error("--threads must be at least 1");
      m_thread_limit = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                             std::size_t(n));
    }
  }
  const std::vector<std::string>& positional() const { return m_positional; }
  /// Lifts the limit of --threads, for a command that reads it otherwise (`symaxis batch`: per job).
  void release_thread_limit() { m_thread_limit.reset(); }
  bool has(const std::string& name) const { return m_values.count(name) != 0; }
  /// The value of --NAME, `fallback` when it is not given.
  std::string get(const std::string& name, const std::string& fallback) const
  {
    auto it = m_values.find(name);
    return it == m_values.end() ? fallback : it->second.front();
  }
  /// The values of an option of several values (empty when it is not given).
  std::vector<std::string> get_all(const std::string& name) const
  {
    auto it = m_values.find(name);
    return it == m_values.end() ? std::vector<std::string>() : it->second;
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
  std::map<std::string, std::vector<std::string>> m_values;
  std::shared_ptr<tbb::global_control> m_thread_limit; // --threads, for the object's lifetime
};

/// printf-style text (for the aligned lines of the reports).
inline std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
inline std::string format(const char* fmt, ...)
{
  va_list args;
  va_start(args, fmt);
  char buffer[1024];
  const int n = std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return n < 0 ? std::string() : std::string(buffer, std::min<std::size_t>(std::size_t(n), sizeof buffer - 1));
}

/// --vertices N, shared by the commands that build work meshes.
inline Option vertices_option()
{
  return {"vertices", "N",
          default_text(CGAL::Symmetry_axis_correspondence::Work_mesh_settings().number_of_work_vertices),
          "vertex count of the work meshes (at least 4)"};
}

/// --wrap always|auto|never, shared by the commands that build work meshes.
inline Option wrap_option()
{
  return {"wrap", "always|auto|never",
          CGAL::Symmetry_axis_correspondence::to_string(CGAL::Symmetry_axis_correspondence::Work_mesh_settings().wrap_mode),
          "work on the genus-zero wrap of the input: always, never, or auto for inputs that are\n"
          "not closed connected manifolds of genus zero"};
}

/// -o/--out DIR; `default_folder` says the default naming (NAME/ or A_to_B/).
inline Option out_option(const std::string& default_folder)
{
  return {"out", "DIR", default_folder, "folder of the output files", 'o'};
}

/// The default output folder of a command on one mesh: the file's name without extension.
inline std::string default_folder(const std::string& file)
{
  return std::filesystem::path(file).stem().string();
}

/// The default output folder of a command on two meshes: A_to_B.
inline std::string default_folder(const std::string& file_a, const std::string& file_b)
{
  return default_folder(file_a) + "_to_" + default_folder(file_b);
}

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

/// Runs `f()`; an `Input_error` it throws about no file in particular (a library step on a mesh
/// in memory) is thrown again naming `file`.
template <class F>
decltype(auto) naming_file(const std::string& file, F&& f)
{
  try {
    return f();
  } catch (const CGAL::Symmetry_axis_correspondence::Input_error& e) {
    if (!e.file().empty())
      throw;
    throw CGAL::Symmetry_axis_correspondence::Input_error(file, e.problem(), e.what());
  }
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
