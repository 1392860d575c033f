// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_ANALYSIS_IO_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_ANALYSIS_IO_H

/// \file Surface_analysis_io.h
/// A `Surface_analysis` saved to a binary file and loaded again (`write_surface_analysis()`,
/// `read_surface_analysis()`), so that a collection's meshes are analysed once for every pair
/// and every process.

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/internal/analysis_io.h>
#include <CGAL/Symmetry_axis_correspondence/internal/analysis_parameters.h>

#include <cstdint>
#include <cstring>
#include <istream>
#include <iterator>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the settings that change a `Surface_analysis` made with the named parameters `np`,
/// as one line of `name=value` pairs: what a saved analysis records and is checked against.
///
/// Two sets of named parameters that give the same text give the same analysis; a cache of
/// analyses keys its files by this text and a hash of the input.
/// \tparam TriangleMesh the mesh type of the analysis
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param np the named parameters of `Surface_analysis`
/// \returns the text
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
std::string surface_analysis_parameters(const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return internal::analysis_parameters_text(
    Work_mesh_settings::from_named_parameters(np),
    Conformal_surface<TriangleMesh>::Feature_settings::from_named_parameters(np),
    Symmetry_axes_settings::from_named_parameters(np), Axis_descriptor_settings::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief a 64-bit hash of a sequence of bytes, such as the contents of an input file, for the
/// `source_hash` of `write_surface_analysis()` (an integrity check, not a cryptographic hash).
/// \param data the bytes
/// \param size their number
/// \param previous the hash of the bytes before these, to hash several buffers as one (0: none)
/// \returns the hash
inline std::uint64_t analysis_source_hash(const void* data, std::size_t size, std::uint64_t previous = 0)
{
  return internal::word_hash(data, size, previous);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief writes `analysis` to `out` in the binary format of a saved analysis (format version 2).
///
/// The file holds everything the pairwise steps use: the work mesh and the locations of the
/// input vertices on it and back, the geodesic samples with their distance fields, the features
/// and their distances, the two factors of the geodesic solver, the harmonic function of the
/// flattening, the symmetry axes with their self-maps, the axis descriptors and the timings, so
/// that loading makes no factorisation. It records the
/// format version, the settings of the analysis (`surface_analysis_parameters()`), the size and
/// a hash of the input mesh, `source_hash`, and a hash of its contents. About 2.9 kB per work
/// vertex (36 MB for a 12,500-vertex work mesh), most of it the 256 geodesic distance fields.
///
/// \tparam TriangleMesh the mesh type of the analysis
/// \param out the stream, opened in binary mode
/// \param analysis the analysis
/// \param source_hash a hash of where the input came from, checked by `read_surface_analysis()`
///   when asked: the bytes of its file (`analysis_source_hash()`), or 0
/// \throws std::ios_base::failure when the stream fails (a full disk)
template <class TriangleMesh>
void write_surface_analysis(std::ostream& out, const Surface_analysis<TriangleMesh>& analysis,
                            std::uint64_t source_hash = 0)
{
  internal::Byte_writer payload;
  internal::Analysis_io<TriangleMesh>::write(payload, analysis, source_hash);
  internal::Byte_writer header;
  header.raw(internal::analysis_magic, sizeof internal::analysis_magic);
  const std::uint32_t version = internal::analysis_format_version, order = internal::analysis_byte_order;
  header.raw(&version, sizeof version);
  header.raw(&order, sizeof order);
  header.u(payload.bytes.size());
  header.u(internal::word_hash(payload.bytes.data(), payload.bytes.size()));
  out.write(header.bytes.data(), std::streamsize(header.bytes.size()));
  out.write(payload.bytes.data(), std::streamsize(payload.bytes.size()));
  if (!out)
    throw std::ios_base::failure("write_surface_analysis: the stream failed");
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads an analysis of `input` that `write_surface_analysis()` wrote, after checking
/// that it is one, whole, of this format version, made with the settings of `np` from this input.
///
/// The analysis read gives the same maps, bit for bit, as the analysis it was saved from. Its
/// `input_mesh()` is `input`, which must outlive it.
///
/// \tparam TriangleMesh the mesh type of the analysis
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param in the stream, opened in binary mode
/// \param input the input mesh the analysis was made from
/// \param np the named parameters the analysis is asked for (those of `Surface_analysis`)
/// \param source_hash when given, the `source_hash` the file must have been written with
/// \returns the analysis
/// \throws Analysis_file_error when the file is not an analysis, of another version, truncated,
///   corrupted (its bytes do not match their hash), made with other settings or from another input
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
std::unique_ptr<Surface_analysis<TriangleMesh>>
read_surface_analysis(std::istream& in, const TriangleMesh& input,
                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values(),
                      std::optional<std::uint64_t> source_hash = std::nullopt)
{
  // a stream that cannot seek (a pipe) is read whole first, so that the sizes can be checked
  std::unique_ptr<std::istringstream> whole;
  std::istream* stream = &in;
  std::istream::pos_type start = in.tellg();
  std::istream::pos_type end = -1;
  if (start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    end = in.tellg();
    in.seekg(start);
  } else {
    in.clear();
    whole.reset(new std::istringstream(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())));
    stream = whole.get();
    start = 0;
    end = std::istream::pos_type(std::streamoff(whole->str().size()));
  }
  const std::uint64_t file_size = std::uint64_t(std::streamoff(end - start));
  char header[internal::analysis_header_size];
  if (file_size < internal::analysis_header_size || !stream->read(header, sizeof header) ||
      std::memcmp(header, internal::analysis_magic, sizeof internal::analysis_magic) != 0)
    throw Analysis_file_error(Analysis_file_problem::not_an_analysis, "not a saved surface analysis");
  std::uint32_t version = 0, order = 0;
  std::uint64_t size = 0, hash = 0;
  std::memcpy(&version, header + 16, 4);
  std::memcpy(&order, header + 20, 4);
  std::memcpy(&size, header + 24, 8);
  std::memcpy(&hash, header + 32, 8);
  if (order != internal::analysis_byte_order)
    throw Analysis_file_error(Analysis_file_problem::other_version, "written on a machine of the other byte order");
  if (version != internal::analysis_format_version)
    throw Analysis_file_error(Analysis_file_problem::other_version,
                              "format version " + std::to_string(version) + ", this program reads version " +
                                std::to_string(internal::analysis_format_version));
  const std::uint64_t available = file_size - internal::analysis_header_size;
  if (size > available)
    throw Analysis_file_error(Analysis_file_problem::truncated, std::to_string(available) + " of its " +
                                                                  std::to_string(size) + " bytes");
  if (size < available)
    throw Analysis_file_error(Analysis_file_problem::corrupted, "bytes after its end");
  internal::Byte_reader r(*stream, size);
  return internal::Analysis_io<TriangleMesh>::read(r, hash, input, surface_analysis_parameters<TriangleMesh>(np),
                                                   Work_mesh_settings::from_named_parameters(np), source_hash);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_ANALYSIS_IO_H
