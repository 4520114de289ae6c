#include <gtest/gtest.h>

#include "drpack/core/rng.hpp"
#include "drpack/neighbor/verlet_list.hpp"

namespace drpack {
namespace {

TEST(VerletList, CellListBuildEqualsBruteForce) {
  Rng rng(3);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 3000; ++i) {
    x.push_back({rng.uniform(0, 0.05), rng.uniform(0, 0.05), rng.uniform(0, 0.1)});
    r.push_back(rng.uniform(1.5e-3, 3.25e-3));
  }
  NeighborList fast, brute;
  build_half_list(x, r, 3e-4, fast);
  build_half_list_brute_force(x, r, 3e-4, brute);
  EXPECT_EQ(fast.start, brute.start);
  EXPECT_EQ(fast.index, brute.index);
  EXPECT_GT(fast.pairs(), 1000u);
}

// Across the faces of a periodic cell, with two, three and many cells along a period (an axis of
// two cells must not list a pair twice), against all pairs by the minimum image.
TEST(VerletList, PeriodicCellBuildEqualsBruteForceAcrossTheFaces) {
  for (double period : {0.0135, 0.02, 0.05}) {
    Rng rng(5);
    const PeriodicCell cell{period, period};
    std::vector<Vec3> x;
    std::vector<double> r;
    for (int i = 0; i < 800; ++i) {
      // Some a little outside the cell: positions stray by up to half the skin between wraps.
      x.push_back(
          {rng.uniform(-1e-4, period + 1e-4), rng.uniform(-1e-4, period + 1e-4), rng.uniform(0, 0.03)});
      r.push_back(rng.uniform(1.0e-3, 2.5e-3));
    }
    NeighborList fast, brute, walled;
    build_half_list(x, r, 3e-4, fast, cell);
    build_half_list_brute_force(x, r, 3e-4, brute, cell);
    build_half_list(x, r, 3e-4, walled);
    EXPECT_EQ(fast.start, brute.start) << period;
    EXPECT_EQ(fast.index, brute.index) << period;
    EXPECT_GT(fast.pairs(), walled.pairs() + 50) << period;  // the pairs across the faces
  }
}

TEST(PeriodicCell, MinimumImageAndWrap) {
  const PeriodicCell cell{0.02, 0.03};
  const Vec3 d = cell.minimum_image({0.019, -0.028, 0.5});
  EXPECT_NEAR(d.x, -0.001, 1e-15);
  EXPECT_NEAR(d.y, 0.002, 1e-15);
  EXPECT_EQ(d.z, 0.5);  // z is never periodic
  const Vec3 w = cell.wrap({-0.001, 0.061, -0.2});
  EXPECT_NEAR(w.x, 0.019, 1e-15);
  EXPECT_NEAR(w.y, 0.001, 1e-15);
  EXPECT_EQ(w.z, -0.2);
  EXPECT_EQ(cell.wrap({-1e-300, 0.0, 0.0}).x, 0.0);  // rounds to the period: that is 0
  EXPECT_EQ(PeriodicCell{}.minimum_image({1.0, 2.0, 3.0}), (Vec3{1.0, 2.0, 3.0}));
}

TEST(VerletList, FindLocatesPairsAndMissesOthers) {
  std::vector<Vec3> x{{0, 0, 0}, {1.0, 0, 0}, {5.0, 0, 0}};
  std::vector<double> r{0.5, 0.5, 0.5};
  NeighborList l;
  build_half_list(x, r, 0.1, l);
  EXPECT_GE(l.find(0, 1), 0);
  EXPECT_EQ(l.find(0, 2), -1);
  EXPECT_EQ(l.find(1, 2), -1);
}

TEST(VerletList, FarOutlierDoesNotBlowUpTheGrid) {
  std::vector<Vec3> x{{0, 0, 0}, {1e5, 1e5, 1e5}, {1e-3, 0, 0}};
  std::vector<double> r{1e-3, 1e-3, 1e-3};
  NeighborList l;
  build_half_list(x, r, 1e-4, l);
  EXPECT_EQ(l.pairs(), 1u);
}

}  // namespace
}  // namespace drpack
