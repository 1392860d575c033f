// read_surface_analysis() on any payload, under a header that is right for it (its size and
// hash), so that the fuzzer reaches the parser of the payload rather than stopping at the hash:
// the input mesh is a fixed octahedron. The file must be loaded or rejected with
// Analysis_file_error; an analysis loaded must be one of the octahedron, whose work mesh is a
// closed surface. The seed corpus holds the payload of the octahedron's own analysis, which
// SYMAXIS_FUZZ_WRITE_SEED=FILE makes the target write (to refresh it after a format change).
#include "fuzz_support.h"

#include <CGAL/Symmetry_axis_correspondence/Surface_analysis_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace symaxis_fuzz;

const auto np = SAC::parameters::number_of_work_vertices(std::size_t(6));

const Mesh& octahedron()
{
  static const Mesh mesh = [] {
    const std::string off = "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                            "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
    Mesh m;
    require(read(reinterpret_cast<const std::uint8_t*>(off.data()), off.size(), "off", m), "the octahedron reads");
    return m;
  }();
  return mesh;
}

// the header of write_surface_analysis() for `payload`
std::string with_header(const std::string& payload)
{
  std::string out(SAC::internal::analysis_magic, sizeof SAC::internal::analysis_magic);
  const std::uint32_t version = SAC::internal::analysis_format_version, order = SAC::internal::analysis_byte_order;
  const std::uint64_t size = payload.size(), hash = SAC::internal::word_hash(payload.data(), payload.size());
  out.append(reinterpret_cast<const char*>(&version), sizeof version);
  out.append(reinterpret_cast<const char*>(&order), sizeof order);
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(reinterpret_cast<const char*>(&hash), sizeof hash);
  return out + payload;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  if (const char* seed = std::getenv("SYMAXIS_FUZZ_WRITE_SEED")) {
    const SAC::Surface_analysis<Mesh> a(octahedron(), np);
    std::ostringstream out(std::ios::binary);
    SAC::write_surface_analysis(out, a);
    std::ofstream(seed, std::ios::binary) << out.str().substr(SAC::internal::analysis_header_size);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(with_header(std::string(reinterpret_cast<const char*>(data), size)), std::ios::binary);
  try {
    const auto a = SAC::read_surface_analysis(in, octahedron(), np);
    const Mesh& w = a->work_mesh().mesh();
    require(CGAL::is_closed(w) && num_vertices(w) >= 4, "the work mesh is a closed surface");
    require(a->conformal_surface().features().agd.size() == num_vertices(w), "an AGD per work vertex");
    require(a->work_mesh().carry_to_input(std::vector<std::array<double, 3>>(num_vertices(w))).size() ==
              num_vertices(octahedron()), "a point per input vertex");
    // the solver rebuilt from its saved factors answers (any values: the factors may be tampered)
    require(a->conformal_surface().solver().distances_from_many_indices({0}).front().size() == num_vertices(w),
            "a distance per work vertex");
  } catch (const SAC::Analysis_file_error&) {
  }
  return 0;
}
