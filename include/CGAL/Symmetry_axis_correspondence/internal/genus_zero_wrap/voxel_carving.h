// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_VOXEL_CARVING_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_VOXEL_CARVING_H

// Part of wrap_genus_zero(): the topology-preserving carving of a voxel grid (`Voxel_carving`),
// the core of the shrink-wrap.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// ---------------------------------------------------------------------------------------------
// Topology-preserving carving of a voxel grid, from a solid box inward, farthest voxels first,
// keeping every voxel within `d0` of the input. Removing only simple voxels keeps the solid a
// topological ball; keeping it well-composed (no two voxels of one colour touching only along
// an edge or at a corner) makes its boundary a closed 2-manifold.
class Voxel_carving
{
public:
  int n[3] = {0, 0, 0};
  std::vector<unsigned char> state; // 0 background, 1 solid, 2 solid kept (near the input)

  std::size_t index(int i, int j, int k) const
  {
    return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
  }
  bool solid(int i, int j, int k) const
  {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
      return false;
    return state[index(i, j, k)] != 0;
  }

  // neighbourhood of (i,j,k) as a 3x3x3 cube of 0/1, with the centre removed
  void cube(int i, int j, int k, bool c[27]) const
  {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          c[(dz + 1) * 9 + (dy + 1) * 3 + (dx + 1)] = solid(i + dx, j + dy, k + dz);
    c[13] = false;
  }

  static bool is_simple(const bool c[27])
  {
    // object: one 26-component among the 26 neighbours
    int label[27];
    std::fill(label, label + 27, -1);
    int comps = 0;
    int stack[27];
    for (int s = 0; s < 27; ++s) {
      if (s == 13 || !c[s] || label[s] >= 0)
        continue;
      if (++comps > 1)
        return false;
      int top = 0;
      stack[top++] = s;
      label[s] = comps;
      while (top > 0) {
        const int u = stack[--top];
        const int ux = u % 3, uy = (u / 3) % 3, uz = u / 9;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int x = ux + dx, y = uy + dy, z = uz + dz;
              if (x < 0 || y < 0 || z < 0 || x > 2 || y > 2 || z > 2)
                continue;
              const int w = z * 9 + y * 3 + x;
              if (w != 13 && c[w] && label[w] < 0) {
                label[w] = comps;
                stack[top++] = w;
              }
            }
      }
    }
    if (comps != 1)
      return false;
    // background: one 6-component, within the 18-neighbourhood, touching a face neighbour
    auto in18 = [](int w) {
      const int x = w % 3, y = (w / 3) % 3, z = w / 9;
      return w != 13 && (x == 1 || y == 1 || z == 1);
    };
    std::fill(label, label + 27, -1);
    const int faces6[6] = {4, 10, 12, 14, 16, 22};
    int bcomps = 0;
    for (int s : faces6) {
      if (c[s] || label[s] >= 0)
        continue;
      if (++bcomps > 1)
        return false;
      int top = 0;
      stack[top++] = s;
      label[s] = bcomps;
      while (top > 0) {
        const int u = stack[--top];
        const int ux = u % 3, uy = (u / 3) % 3, uz = u / 9;
        const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const auto& e : d) {
          const int x = ux + e[0], y = uy + e[1], z = uz + e[2];
          if (x < 0 || y < 0 || z < 0 || x > 2 || y > 2 || z > 2)
            continue;
          const int w = z * 9 + y * 3 + x;
          if (in18(w) && !c[w] && label[w] < 0) {
            label[w] = bcomps;
            stack[top++] = w;
          }
        }
      }
    }
    return bcomps == 1;
  }

  // whether the solid stays well-composed when (i,j,k) becomes background
  bool stays_well_composed(int i, int j, int k) const
  {
    for (int oz = -1; oz <= 0; ++oz)
      for (int oy = -1; oy <= 0; ++oy)
        for (int ox = -1; ox <= 0; ++ox) {
          bool b[2][2][2];
          int count = 0;
          for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
              for (int x = 0; x < 2; ++x) {
                const int a = i + ox + x, bb = j + oy + y, cc = k + oz + z;
                b[x][y][z] = (a == i && bb == j && cc == k) ? false : solid(a, bb, cc);
                count += b[x][y][z];
              }
          // edge configurations: the four voxels around an edge, diagonal pattern
          for (int s = 0; s < 2; ++s) {
            const bool q[3][4] = {{b[s][0][0], b[s][1][0], b[s][0][1], b[s][1][1]},
                                  {b[0][s][0], b[1][s][0], b[0][s][1], b[1][s][1]},
                                  {b[0][0][s], b[1][0][s], b[0][1][s], b[1][1][s]}};
            for (const auto& e : q)
              if (e[0] == e[3] && e[1] == e[2] && e[0] != e[1])
                return false;
          }
          // corner configurations: two voxels of one colour on a main diagonal, six of the other
          if (count == 2 || count == 6) {
            const bool colour = (count == 2);
            const int diag[4][2][3] = {{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {0, 1, 1}},
                                       {{0, 1, 0}, {1, 0, 1}}, {{0, 0, 1}, {1, 1, 0}}};
            for (const auto& dd : diag)
              if (b[dd[0][0]][dd[0][1]][dd[0][2]] == colour && b[dd[1][0]][dd[1][1]][dd[1][2]] == colour)
                return false;
          }
        }
    return true;
  }

  // carves; `distance[v]` is the distance of voxel v's centre to the input
  void carve(const std::vector<float>& distance, float d0)
  {
    const std::size_t total = state.size();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const bool border = i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
          const std::size_t v = index(i, j, k);
          state[v] = border ? 0 : (distance[v] < d0 ? 2 : 1);
        }
    // max-heap on (distance, index): deterministic
    using Entry = std::pair<float, std::uint64_t>;
    std::priority_queue<Entry> heap;
    std::vector<char> queued(total, 0);
    auto push = [&](std::size_t v) {
      if (!queued[v]) {
        queued[v] = 1;
        heap.push(Entry(distance[v], std::uint64_t(v)));
      }
    };
    auto coords = [&](std::size_t v, int& i, int& j, int& k) {
      i = int(v % std::size_t(n[0]));
      j = int((v / std::size_t(n[0])) % std::size_t(n[1]));
      k = int(v / (std::size_t(n[0]) * std::size_t(n[1])));
    };
    for (std::size_t v = 0; v < total; ++v) {
      if (state[v] != 1)
        continue;
      int i, j, k;
      coords(v, i, j, k);
      if (!solid(i + 1, j, k) || !solid(i - 1, j, k) || !solid(i, j + 1, k) ||
          !solid(i, j - 1, k) || !solid(i, j, k + 1) || !solid(i, j, k - 1))
        push(v);
    }
    bool c[27];
    while (!heap.empty()) {
      const std::size_t v = std::size_t(heap.top().second);
      heap.pop();
      queued[v] = 0;
      if (state[v] != 1)
        continue;
      int i, j, k;
      coords(v, i, j, k);
      cube(i, j, k, c);
      // must touch the background through a face, be simple, and keep the solid well-composed
      if (c[4] && c[10] && c[12] && c[14] && c[16] && c[22])
        continue;
      if (!is_simple(c) || !stays_well_composed(i, j, k))
        continue;
      state[v] = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int a = i + dx, b = j + dy, cc = k + dz;
            if (a < 0 || b < 0 || cc < 0 || a >= n[0] || b >= n[1] || cc >= n[2])
              continue;
            const std::size_t w = index(a, b, cc);
            if (state[w] == 1)
              push(w);
          }
    }
  }
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_VOXEL_CARVING_H
