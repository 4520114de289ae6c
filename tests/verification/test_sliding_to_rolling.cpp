// Claim 3: a sphere launched sliding without spin decelerates at mu g and rolls without slipping
// from t = 2 v0 / (7 mu g), at v = 5 v0 / 7.
#include <gtest/gtest.h>

#include "support/builders.hpp"

namespace drpack {
namespace {

TEST(SlidingToRolling, DeceleratesAtMuGAndRollsAtFiveSevenths) {
  SpecimenState s;
  OwnEngine engine;
  const double r = 2.0e-3, kn = 1.0e7, mu = 0.5, v0 = 0.5, g = 9.81;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(kn, 4e6, mu, 0.5)));
  s.particles.add({0, 0, r}, r, test::density);
  const double m = s.particles.mass[0];
  s.particles.position[0].z = r - m * g / kn;  // start at the static overlap
  set_time_step(s, 2.0e-7, DashpotTiming::centred);
  engine.advance(s, 2000);  // settle the normal contact before launching
  s.particles.velocity[0] = {v0, 0, 0};
  s.particles.angular_velocity[0] = {};
  const double t0 = s.time;
  const double t_roll = 2.0 * v0 / (7.0 * mu * g);

  double t_stick = -1.0, v_at_quarter = -1.0;
  while (s.time - t0 < 2.0 * t_roll) {
    engine.advance(s, 1);
    const double t = s.time - t0;
    const double slip = s.particles.velocity[0].x - s.particles.angular_velocity[0].y * r;
    if (v_at_quarter < 0 && t >= 0.25 * t_roll) v_at_quarter = s.particles.velocity[0].x;
    if (t_stick < 0 && slip < 1e-3 * v0) t_stick = t;
  }
  const double deceleration = (v0 - v_at_quarter) / (0.25 * t_roll);
  EXPECT_NEAR(deceleration, mu * g, 0.01 * mu * g);
  EXPECT_NEAR(t_stick, t_roll, 0.01 * t_roll);
  EXPECT_NEAR(s.particles.velocity[0].x, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
}

}  // namespace
}  // namespace drpack
