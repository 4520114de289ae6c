// Rolling resistance (EPSD) against its closed forms:
// - a sphere rolling on a floor under a fully mobilised moment mu_r r m g decelerates at
//   (5/7) mu_r g (the moment over I + m r^2 = 7/5 m r^2, times r) and comes to rest;
// - below the cap the moment is the spring's, -k_r dtheta with k_r = 2.25 k_n mu_r^2 R*^2, and the
//   dashpot acts only there;
// - between two spheres it is a couple: their angular momentum is kept while their relative spin
//   is resisted.
#include <gtest/gtest.h>

#include <cmath>

#include "drpack/physics/rolling_resistance.hpp"
#include "support/builders.hpp"

// A namespace of its own: the file's constants (r, ...) stay out of the other tests' way when
// the tests are compiled together (a unity build).
namespace drpack::verify_rolling_resistance {
namespace {

constexpr double r = 2.0e-3, kn = 1.0e7, g = 9.81;

ContactParams rolling_floor(double mu_r, double eta_r) {
  ContactParams p = test::contact(kn, 4e6, 0.5, 0.5);
  p.rolling_friction = mu_r;
  p.rolling_damping = eta_r;
  return p;
}

TEST(RollingResistance, RollingSphereDeceleratesAtFiveSeventhsMuRGAndStops) {
  const double mu_r = 0.1, v0 = 0.05;
  SpecimenState s;
  OwnEngine engine;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, rolling_floor(mu_r, 0.3)));
  s.particles.add({0, 0, r}, r, test::density);
  const double m = s.particles.mass[0];
  s.particles.position[0].z = r - m * g / kn;
  set_time_step(s, 4.0e-7, DashpotTiming::centred);
  engine.advance(s, 2000);
  s.particles.velocity[0] = {v0, 0, 0};
  s.particles.angular_velocity[0] = {0, v0 / r, 0};  // rolling without slip
  const double a = 5.0 / 7.0 * mu_r * g, t_stop = v0 / a, t0 = s.time;
  double v1 = -1, v2 = -1;
  while (s.time - t0 < 1.5 * t_stop) {
    engine.advance(s, 1);
    const double t = s.time - t0;
    if (v1 < 0 && t >= 0.2 * t_stop) v1 = s.particles.velocity[0].x;
    if (v2 < 0 && t >= 0.6 * t_stop) v2 = s.particles.velocity[0].x;
  }
  EXPECT_NEAR((v1 - v2) / (0.4 * t_stop), a, 0.01 * a);
  EXPECT_NEAR(v1, v0 - a * 0.2 * t_stop, 0.01 * v0);
  EXPECT_LT(std::fabs(s.particles.velocity[0].x), 1e-3 * v0);  // at rest
  EXPECT_LT(std::fabs(s.particles.angular_velocity[0].y), 1e-3 * v0 / r);
}

TEST(RollingResistance, BelowTheCapTheSpringActsAndAtItTheDashpotDoesNot) {
  const RollingResistance law(rolling_floor(0.1, 0.5));
  const double normal_force = 1.0, k_r = 2.25 * kn * 0.01 * r * r, inertia = 1e-9, dt = 1e-6;
  const RollingContact c{{0, 0, -1}, {0, 1e-3, 0}, normal_force, kn, r, inertia};
  Vec3 moment{};
  const Vec3 m1 = law.evaluate(c, moment, dt);
  EXPECT_NEAR(moment.y, -k_r * 1e-3 * dt, 1e-15);  // the spring
  const double dashpot = 0.5 * 2.0 * std::sqrt(inertia * k_r) * 1e-3;
  EXPECT_NEAR(m1.y, moment.y - dashpot, 1e-15);
  const RollingContact fast{{0, 0, -1}, {0, 1e4, 0}, normal_force, kn, r, inertia};
  const Vec3 m2 = law.evaluate(fast, moment, dt);
  EXPECT_NEAR(m2.y, -0.1 * r * normal_force, 1e-15);  // capped at mu_r R* |F_n|, no dashpot
  const RollingContact twist{{0, 0, -1}, {0, 0, 5.0}, normal_force, kn, r, inertia};
  Vec3 none{};
  EXPECT_EQ(law.evaluate(twist, none, dt), Vec3{});  // spin about the normal is not rolling
}

TEST(RollingResistance, BetweenTwoSpheresItIsACouple) {
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  ContactParams p = test::contact(1e6, 4e5, 0.0, 0.5);  // no sliding friction: rolling alone couples them
  p.rolling_friction = 0.2;
  p.rolling_damping = 0.3;
  s.particle_law = ContactLaw(p);
  const double r1 = 2e-3, r2 = 3e-3, overlap = 1e-6;
  s.particles.add({0, 0, 0}, r1, test::density);
  s.particles.add({r1 + r2 - overlap, 0, 0}, r2, test::density);
  s.particles.angular_velocity[0] = {0, 0, 0};
  s.particles.angular_velocity[1] = {0, 20.0, 0};
  const auto spin = [&] {
    Vec3 l{};
    for (std::size_t i = 0; i < 2; ++i) {
      const double inertia = 0.4 * s.particles.mass[i] * s.particles.radius[i] * s.particles.radius[i];
      l += s.particles.angular_velocity[i] * inertia +
           cross(s.particles.position[i], s.particles.velocity[i]) * s.particles.mass[i];
    }
    return l;
  };
  // Held together by the normal spring alone (no gravity, no walls), they separate slowly; the
  // relative spin must fall while the total angular momentum stays.
  const Vec3 l0 = spin();
  set_time_step(s, 1e-7, DashpotTiming::centred);
  engine.advance(s, 2000);
  EXPECT_LT(norm(spin() - l0), 1e-9 * norm(l0));
  EXPECT_LT(s.particles.angular_velocity[1].y - s.particles.angular_velocity[0].y, 20.0);
}

}  // namespace
}  // namespace drpack::verify_rolling_resistance
