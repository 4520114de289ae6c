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
