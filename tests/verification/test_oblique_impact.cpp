// Claim 4: an oblique impact in gross sliding (tan theta well above 3.5 mu (1+e)) leaves
// tangential restitution 1 - mu (1+e) / tan(theta) and spin (5/2) mu (1+e) v_n / R.
// The no-tension clamp is on so that the normal force never pulls: then the friction impulse is
// exactly mu times the normal impulse (1+e) m v_n, which is what the closed form assumes.
#include <gtest/gtest.h>

#include "support/builders.hpp"

namespace drpack {
namespace {

class ObliqueImpact : public ::testing::TestWithParam<double> {};

TEST_P(ObliqueImpact, GrossSlidingClosedForm) {
  const double theta = GetParam() * M_PI / 180.0;
  const double r = 2.0e-3, kn = 1.0e7, mu = 0.1, speed = 1.0;
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(kn, 4e6, mu, 0.3, true)));
  const double vn = speed * std::cos(theta), vt = speed * std::sin(theta);
  s.particles.add({0, 0, r + 1e-7}, r, test::density, {vt, 0, -vn});
  set_time_step(s, contact_duration(kn, s.particles.mass[0], 0.3) / 2000.0, DashpotTiming::centred);
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    engine.advance(s, 1);
    if (s.walls[0].contacts > 0) touched = true;
    if (touched && s.walls[0].contacts == 0) break;
  }
  const Vec3 v = s.particles.velocity[0];
  const double e = v.z / vn;
  ASSERT_GT(std::tan(theta), 3.5 * mu * (1 + e) * 1.5) << "not in gross sliding";
  const double expected_ratio = 1.0 - mu * (1.0 + e) / std::tan(theta);
  const double expected_spin = 2.5 * mu * (1.0 + e) * vn / r;
  EXPECT_NEAR(e, restitution_no_tension(0.3), 0.01 * restitution_no_tension(0.3));
  EXPECT_NEAR(v.x / vt, expected_ratio, 0.02 * expected_ratio);
  EXPECT_NEAR(std::fabs(s.particles.angular_velocity[0].y), expected_spin, 0.02 * expected_spin);
  EXPECT_GT(s.particles.angular_velocity[0].y, 0.0);  // friction opposes +x slip: spin about +y
}

INSTANTIATE_TEST_SUITE_P(AnglesFromNormal, ObliqueImpact, ::testing::Values(60.0, 70.0, 80.0));

}  // namespace
}  // namespace drpack
