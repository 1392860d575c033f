// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_AXIS_ALIGNMENT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_AXIS_ALIGNMENT_H

#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief How `align_symmetry_axes()` finds the best start point of each cyclic alignment
/// (named parameter `cyclic_alignment`). Both give the same cost for every start point (the same
/// floating-point values) and hence the same alignment.
enum class Cyclic_alignment {
  /// Maes' divide and conquer (1990): the optimal paths of different start points do not cross,
  /// so each start is solved between the paths of two others, O(N^2 log N) per pair of axes
  divide_and_conquer,
  /// the dynamic time warping of every start point, sixteen at a time by a vectorised kernel,
  /// O(N^3) per pair of axes (the paper's algorithm)
  every_start
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of the cyclic alignment of `align_symmetry_axes()`; each member's initial
/// value is the default of the named parameter of the same name.
struct Axis_alignment_settings
{
  /// the cost of an unmatched sample
  double gap_cost = 0.5;
  /// the exponent a of the product of the two axes' QAxis in the score Q (1: the paper's Q)
  double axis_quality_exponent = 0.5;
  /// how the start points of each cyclic alignment are searched (both give the same alignment)
  Cyclic_alignment cyclic_alignment = Cyclic_alignment::divide_and_conquer;
  /// the chosen pair of axes is aligned in the other direction when the curvature profiles
  /// alone align that way at a cost lower by more than this fraction (1 or more: never)
  double curvature_direction_margin = 0.05;

  /// \brief reads the named parameters of the alignment, each absent one taking the member's
  /// initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Axis_alignment_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Axis_alignment_settings s;
    s.gap_cost = choose_parameter(get_parameter(np, internal_np::gap_cost), s.gap_cost);
    s.axis_quality_exponent = choose_parameter(get_parameter(np, internal_np::axis_quality_exponent), s.axis_quality_exponent);
    s.cyclic_alignment = choose_parameter(get_parameter(np, internal_np::cyclic_alignment), s.cyclic_alignment);
    s.curvature_direction_margin =
      choose_parameter(get_parameter(np, internal_np::curvature_direction_margin), s.curvature_direction_margin);
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The result of `align_symmetry_axes()`: the chosen pair of axes and the optimal cyclic
/// alignment of their samples, as sample pairs and as one-to-one vertex pairs.
///
/// The map goes from the first mesh to the second. With `reversed` false, sample `i` of axis
/// `axis_1` is nominally paired with sample `(start + i) mod n_2` of axis `axis_2`; with
/// `reversed` true with sample `(start - i) mod n_2`: the second axis is traversed against its
/// own order. The actual pairs follow the warping.
struct Axis_alignment
{
  /// index of the chosen axis among the axes of the first mesh
  std::size_t axis_1 = 0;
  /// index of the chosen axis among the axes of the second mesh
  std::size_t axis_2 = 0;
  /// whether the second axis is traversed against its sample order
  bool reversed = false;
  /// whether `reversed` is the direction of larger Q for these axes, turned by the curvature
  /// profiles (`curvature_direction_margin` of `align_symmetry_axes()`)
  bool turned_by_curvature = false;
  /// the sample of the second axis where the alignment starts (paired with sample 0 of the
  /// first unless the warping leaves it out)
  std::size_t start = 0;
  /// the edit distance D of the alignment (Eq. 4 of the paper)
  double cost = 0;
  /// its score Q = (QAxis_1 QAxis_2)^a / (D + epsilon), the largest over all candidates (a: the
  /// `axis_quality_exponent` of `align_symmetry_axes()`)
  double score = 0;
  ///@{
  /// the number of samples of the two axes
  std::size_t number_of_samples_1 = 0, number_of_samples_2 = 0;
  ///@}
  /// one-to-one (sample of axis_1, sample of axis_2) pairs in the order of the first axis:
  /// one-to-many runs of the warping replaced by their middle sample
  std::vector<std::pair<std::size_t, std::size_t>> sample_pairs;
  /// every (sample, sample) pair of the warping path (before the runs are collapsed)
  std::vector<std::pair<std::size_t, std::size_t>> warping_pairs;
  /// the sample pairs as work-mesh vertex pairs (nearest vertices), duplicates removed: the axis
  /// correspondences cC
  std::vector<std::pair<std::size_t, std::size_t>> work_vertex_pairs;
  /// the same pairs as input vertex pairs (`Work_mesh::input_vertex()`), kept one-to-one (a pair
  /// whose input vertex on either side is already taken is dropped); empty when the alignment
  /// was computed from descriptors alone, without the work meshes
  std::vector<std::pair<std::size_t, std::size_t>> vertex_pairs;

  /// the best cost found for each candidate: `(axis of mesh 1, axis of mesh 2, reversed, start,
  /// cost, score)`, one entry per pair of axes and direction
  struct Candidate
  {
    ///@{
    /// the axis of mesh 1 and the axis of mesh 2 (positions in the axis lists)
    std::size_t axis_1, axis_2;
    ///@}
    /// whether the second axis is traversed against its sample order
    bool reversed;
    /// the sample of the second axis where the alignment starts
    std::size_t start;
    ///@{
    /// the edit distance D of the candidate's best alignment and its score Q
    double cost, score;
    ///@}
  };
  /// the best alignment of every pair of axes in each direction
  std::vector<Candidate> candidates;
  /// seconds of each step
  std::vector<std::pair<std::string, double>> timings;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_AXIS_ALIGNMENT_H
