// symaxis: the command-line program of the Symmetry_axis_correspondence package.
//
//   symaxis info MESH [--vertices N]     input report, work mesh, time of each step
//   symaxis axes MESH [--out DIR]        symmetry planes, axis curves, symmetry map
//                                        (--kind auto|extrinsic|intrinsic: intrinsic self-maps)
//   symaxis eval-symmetry MESH SYM_INFO PID_OR_VTS [--map FILE]   a self-map against mirror pairs
//   symaxis align A B [--out DIR]        optimal alignment of the symmetry axes of A and B
//   symaxis map A B [--method symaxis|bim]  dense map from A to B
//   symaxis wrap IN OUT                  genus-zero wrap of a soup or any surface
//   symaxis render IN OUT.png            a mesh file (coloured PLY included) drawn to PNG
//
// Every subcommand that reads a mesh takes --wrap always|auto|never (default auto): inputs that
// are not closed connected manifolds of genus zero are worked on through their genus-zero wrap.
// Every subcommand takes --threads N: at most N threads (default: every core); the results do
// not depend on it.
//
// Exit codes: 0 success, 1 bad command line, 2 bad input (message on stderr),
// 3 no reflective symmetry (subcommands that need one), 4 internal error, 5 a picture could not
// be drawn (render, --png: f3d or xvfb missing; the other outputs are written).

#include "symaxis/command_align.h"
#include "symaxis/command_axes.h"
#include "symaxis/command_eval.h"
#include "symaxis/command_eval_symmetry.h"
#include "symaxis/command_info.h"
#include "symaxis/command_map.h"
#include "symaxis/command_render.h"
#include "symaxis/command_wrap.h"
#include "symaxis/common.h"

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Command
{
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>&);
};

const Command commands[] = {
  {"info", "MESH [--vertices N]   report on the input and its work mesh", &symaxis::run_info},
  {"axes", "MESH [--out DIR] [--vertices N] [--threshold T] [--kind auto|extrinsic|intrinsic]\n"
           "                              reflective symmetry planes and axis curves", &symaxis::run_axes},
  {"eval-symmetry", "MESH SYM_INFO PID_OR_VTS [--map FILE | --kind K] [--vertices N]\n"
                    "                              a reflective self-map against mirror ground truth",
   &symaxis::run_eval_symmetry},
  {"align", "A B [--out DIR] [--vertices N] [--threshold T] [--samples N] [--gap G] [--quality-exponent E]\n"
            "                              optimal alignment of the symmetry axes of two surfaces", &symaxis::run_align},
  {"eval", "SOURCE TARGET MAP [--gt-identity | --gt-rows F1 F2 | --gt-map FILE | --gt-pid F1 F2]\n"
           "                              [--sym-info FILE | --sym-map FILE] [--pairs all|400|400-truncated]\n"
           "                              [--geodesics heat|dijkstra] [--out DIR]\n"
           "                              benchmark errors of a map against ground truth", &symaxis::run_eval},
  {"map", "A B [--method symaxis|bim] [--out DIR] [--vertices N] [--candidates N] [--no-fallback]\n"
          "                              [--axis-pairs FILE] [--feature-pairs FILE] [--refinement N]\n"
          "                              [--refinement-stiffness S] [--refinement-scale-radius R]\n"
          "                              [--extremity-refit R] [--quiet]\n"
          "                              dense map from A to B (symmetry axes, or Blended Intrinsic Maps)",
   &symaxis::run_map},
  {"wrap", "IN OUT [--vertices N] [--method best|shrink|alpha] [--resolution N]\n"
           "                              genus-zero wrap of a soup or any surface (OFF/PLY/OBJ)", &symaxis::run_wrap},
  {"render", "IN OUT.png [--size WIDTHxHEIGHT] [--view +X|-X|+Y|-Y|+Z|-Z] [--up +X|...|-Z]\n"
             "                              draw a mesh (coloured PLY included) to PNG, no display needed",
   &symaxis::run_render},
};

void print_usage(std::ostream& out)
{
  out << "usage: symaxis COMMAND [ARGS]\n\ncommands:\n";
  for (const Command& c : commands)
    out << "  " << c.name << " " << c.summary << "\n";
  out << "\nevery command takes --threads N: at most N threads (N >= 1, default every core); the results do\n"
         "not depend on it\n";
  out << "info, axes, align and map take --wrap always|auto|never (default "
      << CGAL::Symmetry_axis_correspondence::to_string(CGAL::Symmetry_axis_correspondence::Work_mesh_settings().wrap_mode)
      << ")\n";
  out << "axes, align and map take --png [--size WIDTHxHEIGHT]: pictures of the coloured meshes\n";
  out << "\nexit codes: 0 success, 1 bad command line, 2 bad input, 3 no symmetry, 4 internal error,\n"
         "            5 a picture could not be drawn\n";
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    print_usage(std::cerr);
    return symaxis::exit_usage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return symaxis::exit_ok;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const Command& c : commands) {
    if (name != c.name)
      continue;
    try {
      return c.run(args);
    } catch (const symaxis::Usage_error& e) {
      std::cerr << "symaxis " << name << ": " << e.what() << "\n";
      return symaxis::exit_usage;
    } catch (const symaxis::Render_error& e) {
      std::cerr << "symaxis " << name << ": " << e.what() << "\n";
      return symaxis::exit_no_picture;
    } catch (const CGAL::Symmetry_axis_correspondence::Input_error& e) {
      std::cerr << "symaxis " << name << ": error: " << e.what() << "\n";
      return symaxis::exit_bad_input;
    } catch (const std::exception& e) {
      std::cerr << "symaxis " << name << ": internal error: " << e.what() << "\n";
      return symaxis::exit_internal_error;
    }
  }
  std::cerr << "symaxis: unknown command '" << name << "'\n";
  print_usage(std::cerr);
  return symaxis::exit_usage;
}
