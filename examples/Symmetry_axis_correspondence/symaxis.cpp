// symaxis: the command-line program of the Symmetry_axis_correspondence package.
//
//   symaxis info MESH [--vertices N]     input report, work mesh, time of each step
//   symaxis axes MESH [--out DIR]        symmetry planes, axis curves, symmetry map
//                                        (--kind auto|extrinsic|intrinsic: intrinsic self-maps)
//   symaxis eval-symmetry MESH SYM_INFO PID_OR_VTS [--map FILE]   a self-map against mirror pairs
//   symaxis align A B [--out DIR]        optimal alignment of the symmetry axes of A and B
//   symaxis map A B [--method symaxis|bim]  dense map from A to B
//   symaxis analyze MESH [--cache DIR]  the analysis of a mesh saved for later pairs
//   symaxis batch LIST [--pairs all|template:NAME|file:PAIRS] [--jobs N]  many pairs, each mesh analysed once
//   symaxis wrap IN OUT                  genus-zero wrap of a soup or any surface
//   symaxis render IN OUT.png            a mesh file (coloured PLY included) drawn to PNG
//
// `symaxis help COMMAND` lists the options of a command with their defaults; the manual's page
// on the program describes each command, its outputs and the exit codes.

#include "symaxis/command_align.h"
#include "symaxis/command_analyze.h"
#include "symaxis/command_axes.h"
#include "symaxis/command_batch.h"
#include "symaxis/command_eval.h"
#include "symaxis/command_eval_symmetry.h"
#include "symaxis/command_info.h"
#include "symaxis/command_map.h"
#include "symaxis/command_quality.h"
#include "symaxis/command_render.h"
#include "symaxis/command_transfer.h"
#include "symaxis/command_wrap.h"
#include "symaxis/common.h"
#include "symaxis/huge_pages.h"

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>

#include <CGAL/version.h>

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Command
{
  const symaxis::Command_spec& (*spec)();
  int (*run)(const std::vector<std::string>&);
};

const Command commands[] = {
  {&symaxis::info_spec, &symaxis::run_info},
  {&symaxis::axes_spec, &symaxis::run_axes},
  {&symaxis::eval_symmetry_spec, &symaxis::run_eval_symmetry},
  {&symaxis::align_spec, &symaxis::run_align},
  {&symaxis::eval_spec, &symaxis::run_eval},
  {&symaxis::map_spec, &symaxis::run_map},
  {&symaxis::batch_spec, &symaxis::run_batch},
  {&symaxis::analyze_spec, &symaxis::run_analyze},
  {&symaxis::quality_spec, &symaxis::run_quality},
  {&symaxis::transfer_spec, &symaxis::run_transfer},
  {&symaxis::wrap_spec, &symaxis::run_wrap},
  {&symaxis::render_spec, &symaxis::run_render},
};

#ifndef SYMAXIS_VERSION
#define SYMAXIS_VERSION "unknown"
#endif

void print_usage(std::ostream& out)
{
  out << "usage: symaxis COMMAND [ARGS] [options]\n\ncommands:\n";
  std::size_t width = 0;
  for (const Command& c : commands)
    width = std::max(width, c.spec().name.size());
  for (const Command& c : commands)
    out << "  " << c.spec().name << std::string(width - c.spec().name.size() + 2, ' ') << c.spec().summary << "\n";
  out << "\n'symaxis help COMMAND' or 'symaxis COMMAND --help' lists the options of COMMAND with their defaults.\n"
         "Options are given as --name value or --name=value. Every command takes --threads N (at most N\n"
         "threads, default every core; the results do not depend on it), -q/--quiet and -h/--help.\n"
         "Commands on one mesh write to NAME/ by default (NAME the file's name without extension), commands\n"
         "on two meshes to A_to_B/; -o/--out DIR chooses another folder.\n\n"
      << symaxis::exit_code_help();
}

// SIGINT and SIGTERM remove the temporary files of the outputs being written, then end the run as
// the signal would have: no output is left half written
extern "C" void end_on_signal(int signal)
{
  symaxis::remove_temporary_files();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

const Command* find_command(const std::string& name)
{
  for (const Command& c : commands)
    if (name == c.spec().name)
      return &c;
  return nullptr;
}

} // namespace

int main(int argc, char** argv)
{
  symaxis::use_huge_pages(argv);
  std::signal(SIGINT, end_on_signal);
  std::signal(SIGTERM, end_on_signal);
  if (argc < 2) {
    print_usage(std::cerr);
    return symaxis::exit_usage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || (name == "help" && argc == 2)) {
    print_usage(std::cout);
    return symaxis::exit_ok;
  }
  if (name == "--version" || name == "version") {
    std::cout << "symaxis " << SYMAXIS_VERSION << " (CGAL " << CGAL_VERSION_STR << ")\n";
    return symaxis::exit_ok;
  }
  if (name == "help") {
    const Command* c = find_command(argv[2]);
    if (c == nullptr || argc > 3) {
      std::cerr << "symaxis help: unknown command '" << argv[2] << "'\n";
      print_usage(std::cerr);
      return symaxis::exit_usage;
    }
    symaxis::print_command_help(std::cout, c->spec());
    return symaxis::exit_ok;
  }
  const Command* c = find_command(name);
  if (c == nullptr) {
    std::cerr << "symaxis: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return symaxis::exit_usage;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    return c->run(args);
  } catch (const symaxis::Help_request& h) {
    symaxis::print_command_help(std::cout, *h.spec);
    return symaxis::exit_ok;
  } catch (const symaxis::Usage_error& e) {
    std::cerr << "symaxis " << name << ": " << e.what() << "\n";
    return symaxis::exit_usage;
  } catch (const symaxis::Render_error& e) {
    std::cerr << "symaxis " << name << ": " << e.what() << "\n";
    return symaxis::exit_no_picture;
  } catch (const symaxis::Output_error& e) {
    std::cerr << "symaxis " << name << ": error: " << e.what() << "\n";
    return symaxis::exit_output_error;
  } catch (const CGAL::Symmetry_axis_correspondence::Input_error& e) {
    std::cerr << "symaxis " << name << ": error: " << e.what() << "\n";
    return symaxis::exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "symaxis " << name << ": internal error: " << e.what() << "\n";
    return symaxis::exit_internal_error;
  }
}
