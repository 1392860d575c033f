// The combinatorial pieces of the extrapolation stage (internal/axis_features.h): the linear
// assignment against brute force, unmatched and forbidden pairs, persistent maxima on a graph.
#include <CGAL/Symmetry_axis_correspondence/internal/axis_features.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace {

namespace SAC = CGAL::Symmetry_axis_correspondence;

TEST(Extrapolation, LinearAssignmentIsOptimal)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t n = 1; n <= 6; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> c(n * n);
      for (double& x : c)
        x = u(gen);
      const std::vector<std::size_t> a = SAC::internal::linear_assignment(c, n);
      double got = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        got += c[i * n + a[i]];
      std::vector<std::size_t> perm(n);
      std::iota(perm.begin(), perm.end(), std::size_t(0));
      double best = 1e300;
      do {
        double s = 0.0;
        for (std::size_t i = 0; i < n; ++i)
          s += c[i * n + perm[i]];
        best = std::min(best, s);
      } while (std::next_permutation(perm.begin(), perm.end()));
      std::vector<std::size_t> sorted(a);
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(sorted[i], i) << "not a permutation";
      EXPECT_NEAR(got, best, 1e-12) << "n = " << n;
    }
}

TEST(Extrapolation, AssignmentLeavesCostlyAndForbiddenPairsUnmatched)
{
  const double inf = std::numeric_limits<double>::infinity();
  // 3 rows, 2 columns: row 0 fits column 1, row 1 fits nothing, row 2 may only take column 0
  const std::vector<double> cost = {0.9, 0.1, 0.8, 0.7, 0.2, inf};
  const auto pairs = SAC::internal::assignment_with_unmatched(cost, 3, 2, 0.25);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(std::size_t(0), std::size_t(1)));
  EXPECT_EQ(pairs[1], std::make_pair(std::size_t(2), std::size_t(0)));
  // everything too costly: nothing matched
  EXPECT_TRUE(SAC::internal::assignment_with_unmatched(cost, 3, 2, 0.01).empty());
}

TEST(Extrapolation, PersistentMaximaOfAPath)
{
  // a path graph with peaks 5 (at 1), 9 (at 4), 6 (at 7) separated by valleys 1 and 3
  const std::vector<double> f = {0, 5, 1, 2, 9, 3, 4, 6, 0};
  std::vector<std::vector<std::size_t>> nb(f.size());
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    nb[i].push_back(i + 1);
    nb[i + 1].push_back(i);
  }
  const auto m = SAC::internal::persistent_maxima(nb, f, 0.5);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], std::make_pair(std::size_t(4), 9.0)); // the global maximum: max - min
  EXPECT_EQ(m[1], std::make_pair(std::size_t(1), 4.0)); // 5 dies at the valley 1
  EXPECT_EQ(m[2], std::make_pair(std::size_t(7), 3.0)); // 6 dies at the valley 3
  EXPECT_EQ(SAC::internal::persistent_maxima(nb, f, 3.5).size(), 2u);
}

} // namespace
