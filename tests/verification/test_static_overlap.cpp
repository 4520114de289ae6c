// Claim 2: a sphere at rest on a floor overlaps it by m g / k_n.
#include <gtest/gtest.h>

#include "support/builders.hpp"

namespace drpack {
namespace {

TEST(StaticOverlap, SphereRestingOnFloorOverlapsByWeightOverStiffness) {
  SpecimenState s;
  OwnEngine engine;
  const double r = 2.0e-3, kn = 1.0e7;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(kn, 4e6, 0.8, 0.5)));
  s.particles.add({0, 0, r}, r, test::density);
  set_time_step(s, 1.0e-7, DashpotTiming::centred);
  engine.advance(s, 20000);  // 2 ms: hundreds of damped contact periods
  const double expected = s.particles.mass[0] * 9.81 / kn;
  const double overlap = r - s.particles.position[0].z;
  EXPECT_NEAR(overlap, expected, 0.005 * expected);
}

}  // namespace
}  // namespace drpack
