// Hertz-Mindlin against its closed forms:
// - static overlap under a load: F = 4/3 E* sqrt(R*) delta^(3/2);
// - undamped impact: it lasts t_c = 2 B(2/5, 1/2) (2/5) delta_max / v0 (delta_max from energy,
//   B the Beta function) and rebounds at the impact speed; two spheres conserve momentum;
// - damped impact: the restitution does not depend on the impact speed (the law is scale-free),
//   and it is the input's within 1e-3;
// - Mindlin's tangential stiffness: a tangential load T < mu N displaces the contact by T / S_t,
//   S_t = 8 G* sqrt(R* delta);
// - sliding to rolling: decelerates at mu g and rolls on at 5/7 of the launch speed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drpack/physics/hertz_mindlin.hpp"
#include "support/builders.hpp"

// A namespace of its own: the file's constants (r, ...) stay out of the other tests' way when
// the tests are compiled together (a unity build).
namespace drpack::verify_hertz_mindlin {
namespace {

constexpr double r = 2.0e-3, young = 1.0e8, nu = 0.3, mu = 0.5;

ContactParams hertz(double e_star, double g_star, double restitution, double friction = mu) {
  ContactParams p;
  p.model = ContactModel::hertz_mindlin;
  p.effective_youngs_modulus = e_star;
  p.effective_shear_modulus = g_star;
  p.restitution = restitution;
  p.friction = friction;
  return p;
}

// A sphere on a rigid floor: E* = E / (1 - nu^2), G* = E / (2 (2 - nu)(1 + nu)).
ContactParams on_rigid_floor(double restitution, double friction = mu) {
  const double inf = std::numeric_limits<double>::infinity();
  return hertz(effective_youngs_modulus(young, nu, inf, nu), effective_shear_modulus(young, nu, inf, nu),
               restitution, friction);
}

SpecimenState sphere_above_floor(const ContactParams& p, double z, double vz) {
  SpecimenState s;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, p));
  s.particles.add({0, 0, z}, r, test::density, {0, 0, vz});
  return s;
}

// Hertz's impact time: t_c = 2 (delta_max / v0) int_0^1 (1 - x^(5/2))^(-1/2) dx, and the integral
// is (2/5) B(2/5, 1/2).
double hertz_duration(double k, double m, double v0) {
  const double delta_max = std::pow(5.0 * m * v0 * v0 / (4.0 * k), 0.4);
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * delta_max / v0 * integral;
}

test::WallImpact impact_on_floor(const ContactParams& p, double v0) {
  SpecimenState s = sphere_above_floor(p, r + 1e-7, -v0);
  s.gravity = {};
  const double m = s.particles.mass[0];
  const double k = 4.0 / 3.0 * p.effective_youngs_modulus * std::sqrt(r);
  set_time_step(s, hertz_duration(k, m, v0) / 4000.0, DashpotTiming::centred);
  return test::bounce_off_wall(s, 400000);
}

TEST(HertzMindlin, StaticOverlapCarriesTheWeight) {
  const ContactParams p = on_rigid_floor(0.3);
  SpecimenState s = sphere_above_floor(p, r, 0.0);
  OwnEngine engine;
  const double m = s.particles.mass[0], g = 9.81;
  const double delta = std::pow(3.0 * m * g / (4.0 * p.effective_youngs_modulus * std::sqrt(r)), 2.0 / 3.0);
  s.particles.position[0].z = r - 0.8 * delta;  // released a little short of it
  set_time_step(s, 0.1 * critical_time_step(s), DashpotTiming::centred);
  engine.advance(s, 200000);
  EXPECT_NEAR(r - s.particles.position[0].z, delta, 1e-6 * delta);
  EXPECT_NEAR(HertzMindlin(p).elastic_force(delta, r), m * g, 1e-12 * m * g);
}

TEST(HertzMindlin, UndampedImpactLastsHertzsTimeAndRebounds) {
  const ContactParams p = on_rigid_floor(1.0);
  for (double v0 : {0.1, 1.0}) {
    const test::WallImpact i = impact_on_floor(p, v0);
    SpecimenState s = sphere_above_floor(p, r, 0.0);
    const double k = 4.0 / 3.0 * p.effective_youngs_modulus * std::sqrt(r);
    const double tc = hertz_duration(k, s.particles.mass[0], v0);
    EXPECT_NEAR(i.duration, tc, 1e-3 * tc) << v0;
    EXPECT_NEAR(i.restitution, 1.0, 1e-4) << v0;
  }
}

TEST(HertzMindlin, RestitutionDoesNotDependOnImpactSpeed) {
  const ContactParams p = on_rigid_floor(0.5);
  const double slow = impact_on_floor(p, 0.05).restitution, fast = impact_on_floor(p, 1.0).restitution;
  EXPECT_NEAR(slow, fast, 1e-3);
  // The dashpot has no closed-form restitution, but the 2 sqrt(5/6) factor makes it the input's:
  // within 1e-3 over e = 0.1 to 0.95 (measured here: 0.09994, 0.29996, 0.49997, 0.79999, 0.95000).
  for (double e : {0.1, 0.3, 0.5, 0.8, 0.95})
    EXPECT_NEAR(impact_on_floor(on_rigid_floor(e), 0.5).restitution, e, 1e-3);
}

TEST(HertzMindlin, TwoSpheresConserveMomentum) {
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  const double r1 = 2.0e-3, r2 = 3.0e-3;
  s.particle_law = ContactLaw(hertz(young / (2.0 * (1 - nu * nu)), young / (4.0 * (2 - nu) * (1 + nu)), 0.4));
  s.particles.add({0, 0, 0}, r1, test::density, {0.7, 0.1, 0});
  s.particles.add({r1 + r2 + 1e-7, 0, 0.5e-3}, r2, test::density, {-0.3, 0, 0});
  const auto momentum = [&] {
    return s.particles.velocity[0] * s.particles.mass[0] + s.particles.velocity[1] * s.particles.mass[1];
  };
  const Vec3 p0 = momentum();
  set_time_step(s, 1e-7, DashpotTiming::centred);
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    engine.advance(s, 1);
    worst = std::max(worst, norm(momentum() - p0));
  }
  EXPECT_LT(worst, 1e-12 * norm(p0));
}

TEST(HertzMindlin, TangentialDisplacementMeetsMindlinsStiffness) {
  const HertzMindlin law(on_rigid_floor(1.0, 10.0));  // undamped, no sliding
  const double delta = 2.0e-6, x = 1e-8, dt = 1e-7;
  ContactGeometry g;
  g.normal = {0, 0, -1};
  g.overlap = delta;
  Vec3 spring{};
  const ContactResult c = law.evaluate(g, {x / dt, 0, 0}, 1.0, r, spring, dt);
  const double s_t = 8.0 * law.params().effective_shear_modulus * std::sqrt(r * delta);
  EXPECT_NEAR(c.force.x, -s_t * x, 1e-12 * s_t * x);
  EXPECT_NEAR(c.normal_force, law.elastic_force(delta, r), 1e-12 * c.normal_force);
}

TEST(HertzMindlin, SlidingSphereDeceleratesAtMuGAndRollsAtFiveSevenths) {
  const ContactParams p = on_rigid_floor(0.3);
  SpecimenState s = sphere_above_floor(p, r, 0.0);
  OwnEngine engine;
  const double m = s.particles.mass[0], g = 9.81, v0 = 0.5;
  s.particles.position[0].z =
      r - std::pow(3.0 * m * g / (4.0 * p.effective_youngs_modulus * std::sqrt(r)), 2.0 / 3.0);
  set_time_step(s, 0.2 * critical_time_step(s), DashpotTiming::centred);
  engine.advance(s, 5000);
  s.particles.velocity[0] = {v0, 0, 0};
  s.particles.angular_velocity[0] = {};
  const double t0 = s.time, t_roll = 2.0 * v0 / (7.0 * mu * g);
  double v_at_quarter = -1.0;
  while (s.time - t0 < 2.0 * t_roll) {
    engine.advance(s, 1);
    if (v_at_quarter < 0 && s.time - t0 >= 0.25 * t_roll) v_at_quarter = s.particles.velocity[0].x;
  }
  EXPECT_NEAR((v0 - v_at_quarter) / (0.25 * t_roll), mu * g, 0.01 * mu * g);
  EXPECT_NEAR(s.particles.velocity[0].x, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
}

}  // namespace
}  // namespace drpack::verify_hertz_mindlin
