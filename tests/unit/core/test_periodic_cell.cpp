// The minimum image without a library call is the one nearbyint gives, bitwise, wherever a
// separation can lie, ties and the edges of its fast range included.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drpack/core/periodic_cell.hpp"

namespace drpack {
namespace {

double reference_image(double d, double l) { return d - l * std::nearbyint(d / l); }

TEST(PeriodicCell, MinimumImageIsNearbyintsBitwise) {
  const PeriodicCell cell{0.06, 0.025};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 200000; ++k) {
    const Vec3 d{u(rng) * cell.lx, u(rng) * cell.ly, u(rng)};
    const Vec3 m = cell.minimum_image(d);
    ASSERT_EQ(m.x, reference_image(d.x, cell.lx)) << d.x;
    ASSERT_EQ(m.y, reference_image(d.y, cell.ly)) << d.y;
    ASSERT_EQ(m.z, d.z);
  }
  for (double q : {0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.0, -0.0, 1.0, -1.0}) {
    for (double d : {q * cell.lx, std::nextafter(q * cell.lx, 1.0), std::nextafter(q * cell.lx, -1.0)}) {
      EXPECT_EQ(cell.minimum_image({d, 0.0, 0.0}).x, reference_image(d, cell.lx)) << d;
    }
  }
}

TEST(PeriodicCell, AnAxisWithoutAPeriodIsLeftAsItIs) {
  const PeriodicCell cell{0.05, 0.0};
  EXPECT_EQ(cell.minimum_image({0.04, 0.3, 0.0}).y, 0.3);
  EXPECT_EQ(cell.minimum_image({0.04, 0.3, 0.0}).x, 0.04 - 0.05);
}

}  // namespace
}  // namespace drpack
