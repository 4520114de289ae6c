// Claim 1: a normal impact of the linear spring-dashpot has the closed-form restitution and
// duration, with and without the no-tension clamp; the pair conserves linear momentum.
#include <gtest/gtest.h>

#include "drpack/physics/contact_params.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

using Impact = test::WallImpact;

// Runs a sphere into a floor at 1 m/s, gravity off; steps are 1/2000 of the contact so the
// discretisation error in e and t_c is well below the 1 % tolerance.
Impact sphere_on_wall(double b, bool no_tension) {
  SpecimenState s;
  s.gravity = {};
  const double r = 2.0e-3, kn = 1.0e7;
  const ContactParams p = test::contact(kn, 4.0e6, 0.0, b, no_tension);
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, p));
  s.particles.add({0, 0, r + 1e-6}, r, test::density, {0, 0, -1.0});
  const double m = s.particles.mass[0];
  const double tc = contact_duration(kn, m, b);
  set_time_step(s, tc / 2000.0, DashpotTiming::centred);
  return test::bounce_off_wall(s, 200000);
}

Impact sphere_on_sphere(double b, bool no_tension, double* momentum_error) {
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  const double r1 = 2.0e-3, r2 = 3.0e-3, kn = 1.0e6;
  s.particle_law = ContactLaw(test::contact(kn, 4.0e5, 0.0, b, no_tension));
  s.particles.add({0, 0, 0}, r1, test::density, {0.7, 0, 0});
  s.particles.add({r1 + r2 + 1e-6, 0, 0}, r2, test::density, {-0.3, 0, 0});
  const double m1 = s.particles.mass[0], m2 = s.particles.mass[1];
  const double m_eff = m1 * m2 / (m1 + m2);
  const double tc = contact_duration(kn, m_eff, b);
  set_time_step(s, tc / 2000.0, DashpotTiming::centred);
  const double p0 = m1 * 0.7 - m2 * 0.3;
  double max_dp = 0.0;
  double t_in = -1, t_out = -1;
  for (int k = 0; k < 200000 && t_out < 0; ++k) {
    engine.advance(s, 1);
    const bool touching = norm(s.particles.position[1] - s.particles.position[0]) < r1 + r2;
    if (touching && t_in < 0) t_in = s.time - 0.5 * s.time_step;
    if (t_in >= 0 && !touching) t_out = s.time - 0.5 * s.time_step;
    const double p = m1 * s.particles.velocity[0].x + m2 * s.particles.velocity[1].x;
    max_dp = std::max(max_dp, std::fabs(p - p0));
  }
  *momentum_error = max_dp / std::fabs(m1 * 0.7);
  const double v_rel = s.particles.velocity[1].x - s.particles.velocity[0].x;
  return {v_rel / 1.0, t_out - t_in};
}

class NormalImpact : public ::testing::TestWithParam<double> {};

TEST_P(NormalImpact, SphereOnWallMatchesClosedForm) {
  const double b = GetParam();
  const Impact imp = sphere_on_wall(b, false);
  const double m = test::density * 4.0 / 3.0 * M_PI * 8e-9;
  EXPECT_NEAR(imp.restitution, restitution_from_damping_ratio(b), 0.01 * restitution_from_damping_ratio(b));
  EXPECT_NEAR(imp.duration, contact_duration(1.0e7, m, b), 0.01 * contact_duration(1.0e7, m, b));
}

TEST_P(NormalImpact, SphereOnSphereMatchesClosedFormAndConservesMomentum) {
  const double b = GetParam();
  double dp = 1.0;
  const Impact imp = sphere_on_sphere(b, false, &dp);
  const double m1 = test::density * 4.0 / 3.0 * M_PI * 8e-9;
  const double m2 = test::density * 4.0 / 3.0 * M_PI * 27e-9;
  const double tc = contact_duration(1.0e6, m1 * m2 / (m1 + m2), b);
  EXPECT_NEAR(imp.restitution, restitution_from_damping_ratio(b), 0.01 * restitution_from_damping_ratio(b));
  EXPECT_NEAR(imp.duration, tc, 0.01 * tc);
  EXPECT_LT(dp, 1e-13);  // equal and opposite pair forces: round-off only
}

TEST_P(NormalImpact, NoTensionClampMatchesSchwagerPoeschel) {
  const double b = GetParam();
  if (b == 0.0) GTEST_SKIP() << "without damping the clamp never acts";
  const double expected = restitution_no_tension(b);
  EXPECT_NEAR(sphere_on_wall(b, true).restitution, expected, 0.01 * expected);
  double dp = 1.0;
  EXPECT_NEAR(sphere_on_sphere(b, true, &dp).restitution, expected, 0.01 * expected);
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, NormalImpact, ::testing::Values(0.0, 0.1, 0.3, 0.5));

TEST(NormalImpactClosedForms, ReferenceValues) {
  EXPECT_NEAR(restitution_from_damping_ratio(0.5), 0.1630, 5e-5);
  EXPECT_NEAR(restitution_no_tension(0.5), 0.2984, 5e-5);
  EXPECT_NEAR(damping_ratio_from_restitution(restitution_from_damping_ratio(0.3)), 0.3, 1e-12);
}

}  // namespace
}  // namespace drpack
