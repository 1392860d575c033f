// The first steps of the method on small OFF inputs: read_input(), the work mesh (remeshed to
// 200 vertices, never wrapped), its classification and the search of symmetry planes
// (extrinsic only). Inputs of more than 300 vertices are skipped: the target looks for crashes
// and hangs on odd geometry, not for the cost of big meshes.
#include "fuzz_support.h"

#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/extract_symmetry_axes.h>

#include <cmath>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace symaxis_fuzz;
  Mesh mesh;
  SAC::Input_report report;
  if (!read(data, size, "off", mesh, &report) || num_vertices(mesh) > 300)
    return 0;
  try {
    const SAC::Work_mesh<Mesh> work(mesh, SAC::parameters::number_of_work_vertices(
                                            200, SAC::parameters::wrap_mode(SAC::Wrap_mode::never)));
    require(work.mesh().is_valid(false), "a valid work mesh");
    const SAC::Mesh_classification c = SAC::classify_mesh(work.mesh());
    require(c.is_closed_genus_zero_manifold(), "a closed genus-zero work mesh");
    std::vector<SAC::Symmetry_axis<Point>> axes;
    SAC::extract_symmetry_axes(work, std::back_inserter(axes),
                               SAC::parameters::symmetry_kind_selection(
                                 SAC::Symmetry_kind_selection::extrinsic,
                                 SAC::parameters::number_of_symmetry_samples(300)));
    for (const auto& a : axes)
      require(std::isfinite(a.quality) && !a.polyline.empty(), "an axis with a finite quality and a polyline");
  } catch (const SAC::Input_error&) {
    // an input that is not usable without the shrink-wrap: rejected, as the program does
  }
  return 0;
}
