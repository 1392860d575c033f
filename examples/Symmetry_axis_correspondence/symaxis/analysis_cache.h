// The cache of saved analyses of `--cache DIR` (map, batch, analyze): one file per input and
// settings, DIR/NAME-FFFFFFFFFFFFFFFF-PPPPPPPPPPPPPPPP.analysis, F the hash of the input file's
// bytes, P the hash of the settings (`surface_analysis_parameters()`). A file that does not load
// (another version, truncated, corrupted, other settings or input) is reported in one line on
// stderr and replaced; every file is written under a temporary name and renamed when whole.

#ifndef SYMAXIS_ANALYSIS_CACHE_H
#define SYMAXIS_ANALYSIS_CACHE_H

#include "common.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis_io.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace symaxis {

namespace SAC = CGAL::Symmetry_axis_correspondence;

/// --cache DIR, shared by the commands that analyse meshes for pairs (map, batch, analyze).
inline Option cache_option()
{
  return {"cache", "DIR", "",
          "the analysis of each input loaded from the cache folder DIR, or computed and saved there\n"
          "(one file per input file and settings; a file that does not load is replaced)"};
}

/// The hash of the bytes of `file` (`analysis_source_hash()`).
inline std::uint64_t file_bytes_hash(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw SAC::Input_error(file, SAC::Input_problem::unreadable_file, "cannot be opened");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return SAC::analysis_source_hash(bytes.data(), bytes.size());
}

inline std::string hex16(std::uint64_t x)
{
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(x));
  return s;
}

/// Writes `analysis` to `path` (`write_surface_analysis()`, through `Output_file`).
inline void save_analysis_file(const std::filesystem::path& path, const SAC::Surface_analysis<Mesh>& analysis,
                               std::uint64_t source)
{
  write_output_file(path, [&](std::ostream& out) {
    try {
      SAC::write_surface_analysis(out, analysis, source);
    } catch (const std::ios_base::failure&) {
      throw Output_error("cannot write " + path.string() + " (disk full or file system error)");
    }
  });
}

/// What `cached_analysis()` did: loaded the file, or analysed (and why).
struct Cache_use
{
  std::filesystem::path file;
  bool loaded = false;
  double seconds = 0; // to load, or to analyse and save
};

/// The analysis of `mesh`, read from `file`, with the named parameters `np`: loaded from the
/// cache folder `dir` when it holds a valid one, otherwise computed and saved there.
template <class NamedParameters>
std::unique_ptr<SAC::Surface_analysis<Mesh>> cached_analysis(const std::string& file, const Mesh& mesh,
                                                              const std::filesystem::path& dir,
                                                              const NamedParameters& np, Cache_use* use = nullptr)
{
  CGAL::Real_timer timer;
  timer.start();
  const std::uint64_t source = file_bytes_hash(file);
  const std::string parameters = SAC::surface_analysis_parameters<Mesh>(np);
  const std::filesystem::path path =
    dir / (std::filesystem::path(file).stem().string() + "-" + hex16(source) + "-" +
           hex16(SAC::analysis_source_hash(parameters.data(), parameters.size())) + ".analysis");
  if (use)
    use->file = path;
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    try {
      std::unique_ptr<SAC::Surface_analysis<Mesh>> a = SAC::read_surface_analysis(in, mesh, np, source);
      if (use) {
        use->loaded = true;
        use->seconds = timer.time();
      }
      return a;
    } catch (const SAC::Analysis_file_error& e) {
      std::cerr << "symaxis: cache: " << path.string() << ": " << e.what() << " ("
                << SAC::to_string(e.problem()) << "); analysing " << file << " again\n";
    }
  }
  auto a = naming_file(file, [&] { return std::make_unique<SAC::Surface_analysis<Mesh>>(mesh, np); });
  create_output_directory(dir);
  save_analysis_file(path, *a, source);
  if (use)
    use->seconds = timer.time();
  return a;
}

} // namespace symaxis

#endif // SYMAXIS_ANALYSIS_CACHE_H
