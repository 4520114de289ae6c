#include <gtest/gtest.h>

#include <algorithm>

#include "drpack/core/particles.hpp"
#include "drpack/core/rng.hpp"

namespace drpack {
namespace {

// A resumed stage may hold its particles in another order; its totals must not move by an ulp.
TEST(ParticleStore, TotalsDoNotDependOnTheStorageOrder) {
  Rng rng(5);
  std::vector<double> radii;
  for (int i = 0; i < 5000; ++i) radii.push_back(rng.uniform(1.5e-3, 3.25e-3));
  ParticleStore a, b;
  for (double r : radii) a.add({}, r, 2650.0);
  std::reverse(radii.begin(), radii.end());
  std::rotate(radii.begin(), radii.begin() + 1234, radii.end());
  for (double r : radii) b.add({}, r, 2650.0);
  EXPECT_EQ(a.solid_volume(), b.solid_volume());
  EXPECT_EQ(a.total_mass(), b.total_mass());
  EXPECT_NEAR(a.total_mass(), 2650.0 * a.solid_volume(), 1e-12 * a.total_mass());
}

}  // namespace
}  // namespace drpack
