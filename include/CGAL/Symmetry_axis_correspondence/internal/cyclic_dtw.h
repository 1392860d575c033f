// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CYCLIC_DTW_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CYCLIC_DTW_H

// Dynamic time warping of Eq. 5 of Liu, Kim, Funkhouser (SGP 2012) between a string A and every
// rotation of a cyclic string B:
//   D(i, j) = min( D(i-1, j-1) + g(a_i, b_j),
//                  D(i-1, j)   + min(g(a_i, b_j), gap),
//                  D(i, j-1)   + min(g(a_i, b_j), gap) ),   D(i, 0) = i gap, D(0, j) = j gap.
// Fixing the cut of A and trying every cut of B gives the cyclic optimum (Maes 1990). The costs
// are given as a "doubled" matrix: row i holds g(a_i, b_{m mod nb}) for m = 0 .. 2 nb + lanes,
// so that rotation s reads row i from column s on, and `lanes` consecutive rotations read
// consecutive columns: they are computed together, each lane an independent recurrence, which
// breaks the serial dependency of the row scan and lets the compiler vectorise.
// min(x + m, y + m) == min(x, y) + m exactly in IEEE arithmetic (rounding is monotonic), so the
// lane kernel and the scalar traceback compute bit-identical values. The table is in single
// precision: twice the lanes per SSE instruction (the kernel is 2x faster), and a sum of a few
// hundred costs of order 1 keeps about 6 significant digits, far below the differences that
// decide an alignment.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// 16 rotations at a time: with 8, GCC -O3 vectorises only part of the cell update (1.2 ns per
// cell and rotation on the benchmark machine); with 16 the whole loop (0.35-0.45 ns); with 32,
// register pressure makes it slower again (0.6-0.7 ns).
constexpr std::size_t dtw_lanes = 16;

// Row-major doubled cost matrix of a string of `na` against the cyclic string of `nb`.
struct Doubled_costs
{
  std::size_t na = 0, nb = 0, width = 0;
  std::vector<float> values; // na x width

  Doubled_costs() = default;
  Doubled_costs(std::size_t na_, std::size_t nb_)
    : na(na_), nb(nb_), width(2 * nb_ + dtw_lanes), values(na_ * width)
  {}
  // the cost of a_i against the rotated b at position j for rotation s
  float at(std::size_t i, std::size_t j, std::size_t s) const { return values[i * width + s + j]; }
  // fills the columns m >= nb by periodicity once the first nb columns of every row are set
  void wrap()
  {
    for (std::size_t i = 0; i < na; ++i)
      for (std::size_t m = nb; m < width; ++m)
        values[i * width + m] = values[i * width + (m % nb)];
  }
};

// D(na, nb) for the rotations s0 .. s0 + dtw_lanes - 1 (lanes past nb - 1 are garbage).
// `result` receives dtw_lanes values.
// `buffer` is scratch space of 2 (nb + 1) dtw_lanes floats.
inline void dtw_lane_block(const Doubled_costs& c, std::size_t s0, double gap_cost, double* result,
                           std::vector<float>& buffer)
{
  constexpr std::size_t L = dtw_lanes;
  const std::size_t nb = c.nb;
  const float gap = float(gap_cost);
  buffer.resize(2 * (nb + 1) * L);
  float* prev = buffer.data();
  float* cur = prev + (nb + 1) * L;
  for (std::size_t j = 0; j <= nb; ++j)
    for (std::size_t k = 0; k < L; ++k)
      prev[j * L + k] = float(j) * gap;
  for (std::size_t i = 1; i <= c.na; ++i) {
    const float* row = c.values.data() + (i - 1) * c.width + s0;
    // the running row values stay in a local array (registers): no aliasing with the tables
    float left[L];
    for (std::size_t k = 0; k < L; ++k)
      left[k] = cur[k] = float(i) * gap;
    for (std::size_t j = 1; j <= nb; ++j) {
      const float* g = row + (j - 1);
      const float* diag = prev + (j - 1) * L;
      const float* up = prev + j * L;
      for (std::size_t k = 0; k < L; ++k) {
        const float gk = g[k];
        const float m = gk < gap ? gk : gap;
        const float a = diag[k] + gk;
        const float u = up[k] < left[k] ? up[k] : left[k];
        const float b = u + m;
        left[k] = a < b ? a : b;
      }
      float* out = cur + j * L;
      for (std::size_t k = 0; k < L; ++k)
        out[k] = left[k];
    }
    std::swap(prev, cur);
  }
  for (std::size_t k = 0; k < L; ++k)
    result[k] = prev[nb * L + k];
}

// One cell of the recurrence, in the lane kernel's order of operations (so that the values are
// bit-identical): diagonal, up and left neighbours, the cost g of the cell.
inline float dtw_cell(float diag, float up, float left, float g, float gap)
{
  const float m = g < gap ? g : gap;
  const float a = diag + g;
  const float b = (up < left ? up : left) + m;
  return a < b ? a : b;
}

// The step back from a cell of value `here` on an optimal path: 0 diagonal, 1 up, 2 left
// (diagonal first, then up, then left).
inline int dtw_back_step(float here, float diag, float up, float left, float g, float gap)
{
  const float m = g < gap ? g : gap;
  if (diag + g == here)
    return 0;
  if (up <= left && up + m == here)
    return 1;
  return 2;
}

// One step of an optimal alignment path: (i, j) 0-based positions in A and in the rotated B,
// and whether the step pairs them (true) or leaves one of them unmatched (a gap).
struct Dtw_step
{
  std::size_t i, j;
  bool match;
};

// The full table and an optimal path for rotation s, in increasing order. The cost is the
// same value as the lane kernel's.
inline double dtw_traceback(const Doubled_costs& c, std::size_t s, double gap_cost,
                            std::vector<Dtw_step>& path)
{
  const std::size_t na = c.na, nb = c.nb, w = nb + 1;
  const float gap = float(gap_cost);
  std::vector<float> d((na + 1) * w);
  for (std::size_t j = 0; j <= nb; ++j)
    d[j] = float(j) * gap;
  for (std::size_t i = 1; i <= na; ++i) {
    d[i * w] = float(i) * gap;
    for (std::size_t j = 1; j <= nb; ++j)
      d[i * w + j] =
        dtw_cell(d[(i - 1) * w + j - 1], d[(i - 1) * w + j], d[i * w + j - 1], c.at(i - 1, j - 1, s), gap);
  }
  path.clear();
  std::size_t i = na, j = nb;
  while (i > 0 || j > 0) {
    if (i == 0) {
      path.push_back({0, --j, false});
      continue;
    }
    if (j == 0) {
      path.push_back({--i, 0, false});
      continue;
    }
    const float gk = c.at(i - 1, j - 1, s);
    const int step =
      dtw_back_step(d[i * w + j], d[(i - 1) * w + j - 1], d[(i - 1) * w + j], d[i * w + j - 1], gk, gap);
    // a gap step: a_i paired again with b_j (a one-to-many run), or left out
    path.push_back({i - 1, j - 1, step == 0 || gk <= gap});
    if (step != 2)
      --i;
    if (step != 1)
      --j;
  }
  std::reverse(path.begin(), path.end());
  return d[na * w + nb];
}

// The recurrence above restricted, for rotation s, to the cells of row i (0 .. na) whose
// absolute column s + j of the doubled matrix lies in [lo[i], hi[i]] (cells outside are +inf).
// Returns D(na, nb) and writes the row bounds, in absolute columns, of the optimal path that
// dtw_traceback() would pick among the allowed cells (diagonal first, then up, then left).
// `lo` and `hi` must be non-decreasing (the bounds of monotone paths). `table` is scratch space
// of (na + 1) (nb + 2) floats: only the allowed cells and the ones just outside them, set to
// +inf, are written and read, so the work is proportional to the region's area.
inline float dtw_restricted(const Doubled_costs& c, std::size_t s, float gap, const std::vector<std::size_t>& lo,
                            const std::vector<std::size_t>& hi, std::vector<float>& table,
                            std::vector<std::size_t>& path_lo, std::vector<std::size_t>& path_hi)
{
  const std::size_t na = c.na, nb = c.nb, w = nb + 2;
  const float inf = std::numeric_limits<float>::infinity();
  table.resize((na + 1) * w);
  // row i, relative column j (-1 .. nb) is table[i * w + j + 1]
  auto row = [&](std::size_t i) { return table.data() + i * w + 1; };
  std::vector<std::size_t> first(na + 1), last(na + 1);
  for (std::size_t i = 0; i <= na; ++i) {
    first[i] = (std::max)(lo[i], s) - s;
    last[i] = (std::min)(hi[i], s + nb) - s;
  }
  // the cells next to the region that the recurrence and the traceback read: left of each row
  // (before the row is computed), and right of each row up to the next row's end
  auto fence = [&](std::size_t i) {
    float* r = row(i);
    const std::size_t end = i < na ? (std::max)(last[i], last[i + 1]) : last[i];
    for (std::size_t j = last[i] + 1; j <= end && j <= nb; ++j)
      r[j] = inf;
  };
  for (std::size_t i = 0; i <= na; ++i)
    row(i)[std::ptrdiff_t(first[i]) - 1] = inf;
  {
    float* r = row(0);
    for (std::size_t j = first[0]; j <= last[0]; ++j)
      r[j] = float(j) * gap;
    fence(0);
  }
  for (std::size_t i = 1; i <= na; ++i) {
    const float* p = row(i - 1);
    float* r = row(i);
    const float* g = c.values.data() + (i - 1) * c.width + s; // g[j - 1] = cost of (i - 1, j - 1)
    std::size_t j = first[i];
    if (j == 0) {
      r[0] = float(i) * gap;
      j = 1;
    }
    for (; j <= last[i]; ++j)
      r[j] = dtw_cell(p[j - 1], p[j], r[j - 1], g[j - 1], gap);
    fence(i);
  }
  path_lo.assign(na + 1, s + nb);
  path_hi.assign(na + 1, s);
  std::size_t i = na, j = nb;
  auto visit = [&]() {
    path_lo[i] = (std::min)(path_lo[i], s + j);
    path_hi[i] = (std::max)(path_hi[i], s + j);
  };
  visit();
  while (i > 0 || j > 0) {
    if (i == 0) {
      --j;
    } else if (j == 0) {
      --i;
    } else {
      const int step = dtw_back_step(row(i)[j], row(i - 1)[j - 1], row(i - 1)[j], row(i)[j - 1],
                                     c.at(i - 1, j - 1, s), gap);
      if (step != 2)
        --i;
      if (step != 1)
        --j;
    }
    visit();
  }
  return row(na)[nb];
}

// D(na, nb) of every rotation of B, by the divide and conquer of Maes (1990): optimal paths of
// different rotations do not cross in the doubled matrix, so the path of rotation m lies
// between those of rotations l < m < r, and each level of the recursion fills about one
// doubled matrix: O(na nb log nb) cells instead of the O(na nb^2) of the lane kernel. Totals
// are those of the recurrence (dtw_lane_block()'s values wherever an optimal path of the float
// sums lies in the region, which the non-crossing argument gives up to rounding in near-ties).
inline void dtw_all_rotations(const Doubled_costs& c, double gap_cost, std::vector<double>& totals)
{
  const std::size_t na = c.na, nb = c.nb;
  const float gap = float(gap_cost);
  totals.assign(nb, 0.0);
  std::vector<float> table;
  std::vector<std::size_t> open_lo(na + 1, 0), open_hi(na + 1, 2 * nb);
  std::vector<std::size_t> lo0, hi0;
  totals[0] = double(dtw_restricted(c, 0, gap, open_lo, open_hi, table, lo0, hi0));
  if (nb < 2)
    return;
  // the path of rotation nb is that of rotation 0 moved by nb (the costs are periodic): its
  // right bound closes the first band
  std::vector<std::size_t> hin(hi0);
  for (std::size_t& x : hin)
    x += nb;
  struct Range
  {
    std::size_t l, r;
    std::vector<std::size_t> l_lo, r_hi; // left bound of l's path, right bound of r's
  };
  std::vector<Range> stack;
  stack.push_back({0, nb, lo0, hin});
  std::vector<std::size_t> plo, phi;
  while (!stack.empty()) {
    Range g = std::move(stack.back());
    stack.pop_back();
    if (g.r - g.l < 2)
      continue;
    const std::size_t m = (g.l + g.r) / 2;
    totals[m] = double(dtw_restricted(c, m, gap, g.l_lo, g.r_hi, table, plo, phi));
    // dtw_restricted() assigns plo and phi afresh: they can be moved out
    stack.push_back({m, g.r, std::move(plo), std::move(g.r_hi)});
    stack.push_back({g.l, m, std::move(g.l_lo), std::move(phi)});
  }
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CYCLIC_DTW_H
