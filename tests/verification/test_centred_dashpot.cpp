// Claim: drpack's wall dashpots, evaluated at the full-step velocity (physics/centred_dashpot.hpp),
// are a second-order discretisation of the same law: a normal impact on a wall keeps the
// closed-form restitution at coarse steps, where the half-step (lagged) dashpot is first order
// and drifts from it; and the wall takes exactly the impulse the sphere loses, so centring moves
// no momentum out of the books.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "drpack/physics/contact_params.hpp"
#include "support/builders.hpp"

namespace drpack::verify_centred_dashpot {
namespace {

constexpr double r = 1.5e-3, kn = 1.0e7, b = 0.5, v0 = 1.0;

SpecimenState sphere_towards_floor() {
  SpecimenState s;
  s.gravity = {};
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(kn, 4.0e6, 0.0, b)));
  s.particles.add({0, 0, r + 1e-7}, r, test::density, {0, 0, -v0});
  return s;
}

// The restitution of the impact at `steps_per_contact` steps in the closed-form contact duration.
double restitution(DashpotTiming timing, double steps_per_contact) {
  SpecimenState s = sphere_towards_floor();
  OwnEngine engine(timing);
  set_time_step(s, contact_duration(kn, s.particles.mass[0], b) / steps_per_contact, timing);
  return test::bounce_off_wall(engine, s, 100000).restitution;
}

TEST(CentredDashpot, ANormalImpactKeepsItsRestitutionAtCoarseSteps) {
  const double e = restitution_from_damping_ratio(b);
  for (double steps : {10.0, 20.0, 40.0, 80.0}) {
    const double centred = restitution(DashpotTiming::centred, steps);
    const double lagged = restitution(DashpotTiming::lagged, steps);
    // The table in docs/verification.md.
    std::cout << fmt::format("{} steps per contact: e {:.5f}, centred {:.5f}, lagged {:.5f}\n", steps, e,
                             centred, lagged);
    EXPECT_LT(std::fabs(centred - e), 0.5 * std::fabs(lagged - e)) << steps << " steps per contact";
  }
  // Second order: twice the steps, about a quarter of the error (the contact's start and end fall
  // between steps, so the ratio scatters; 3 is a clear margin over first order's 2).
  const double coarse = std::fabs(restitution(DashpotTiming::centred, 20.0) - e);
  const double fine = std::fabs(restitution(DashpotTiming::centred, 80.0) - e);
  EXPECT_GT(coarse / fine, 3.0 * 3.0);
}

TEST(CentredDashpot, TheWallTakesTheImpulseTheSphereLoses) {
  SpecimenState s = sphere_towards_floor();
  OwnEngine engine;
  set_time_step(s, contact_duration(kn, s.particles.mass[0], b) / 30.0, DashpotTiming::centred);
  const double p_in = s.particles.mass[0] * s.particles.velocity[0].z;
  double impulse_on_wall = 0.0;
  for (int k = 0; k < 1000; ++k) {
    engine.advance(s, 1);
    impulse_on_wall += s.walls[0].force.z * s.time_step;
  }
  const double p_out = s.particles.mass[0] * s.particles.velocity[0].z;
  EXPECT_NEAR(impulse_on_wall, p_in - p_out, 1e-12 * std::fabs(p_in));
}

}  // namespace
}  // namespace drpack::verify_centred_dashpot
