// Claim: what limits the time step in a settled bed is a sphere held by several contacts, not
// one contact. Their springs couple the sphere's spin and slide into modes stiffer than one
// contact's. With the dashpots evaluated half a step late (velocity Verlet, the peers), the
// dashpots, which scale with the springs, damp those modes more heavily, which shortens the
// explicit limit further: scripts/studies/time_step_modes.py runs that integrator on the linearised
// contacts of one sphere, and the largest stable step is 0.536 of the single-contact limit in a
// corner of two walls and the floor, 0.395 in a square tube of four walls. drpack centres the
// wall dashpots (physics/centred_dashpot.hpp), and damping then no longer shortens the limit:
// the corner is stable up to 1.5 of it, the tube up to 1.35. The engine must show both: a small
// disturbance decays just below each limit and grows above it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drpack/core/error.hpp"
#include "drpack/physics/time_step.hpp"
#include "support/builders.hpp"

// A namespace of its own: the file's constants (r, ...) stay out of the other tests' way when
// the tests are compiled together (a unity build).
namespace drpack::verify_damped_stability {
namespace {

constexpr double r = 1.5e-3;  // the smallest U153 spheres

const ContactParams& wall_law() {
  static const ContactParams p = test::contact(1.0e7, 4.0e6, 0.8, 0.5);
  return p;
}

// Runs `steps` at `fraction` of the single-contact limit with the wall dashpots' `timing`;
// returns |spin| at the end over its start. Stable, the spin decays to round-off (1e-15 rad/s and
// below); unstable, it grows until the contacts slide (or the overlap runs away: that counts as
// growth too).
double spin_growth(SpecimenState s, double fraction, int steps,
                   DashpotTiming timing = DashpotTiming::lagged) {
  const double single = contact_critical_time_step(wall_law(), s.particles.mass[0], s.particles.radius[0]);
  OwnEngine engine(timing);
  set_time_step(s, fraction * single, timing);
  const double start = norm(s.particles.angular_velocity[0]);
  try {
    engine.advance(s, static_cast<std::uint64_t>(steps));
  } catch (const SimulationError&) {
    return std::numeric_limits<double>::infinity();
  }
  return norm(s.particles.angular_velocity[0]) / start;
}

// A sphere at rest in the corner of two side walls and the floor under a diagonal body force strong
// enough (1e5 m/s2) that a spin of 1e-3 rad/s stays far below sliding.
SpecimenState corner() {
  SpecimenState s;
  s.walls.push_back(test::plane("x-", {1, 0, 0}, 0.0, wall_law()));
  s.walls.push_back(test::plane("y-", {0, 1, 0}, 0.0, wall_law()));
  s.walls.push_back(test::plane("z-", {0, 0, 1}, 0.0, wall_law()));
  const double g = 1.0e5;
  s.gravity = Vec3{-1.0, -1.0, -1.0} * (g / std::sqrt(3.0));
  s.particles.add({r, r, r}, r, test::density);
  const double overlap = s.particles.mass[0] * g / std::sqrt(3.0) / wall_law().normal_stiffness;
  s.particles.position[0] = Vec3{r, r, r} - Vec3{overlap, overlap, overlap};  // static from the start
  s.particles.angular_velocity[0] = {0.3e-3, -0.2e-3, 1.0e-3};
  return s;
}

// A sphere squeezed by 1 um in a square tube of four walls (10 N on each), no gravity.
SpecimenState tube() {
  SpecimenState s;
  const double width = 2.0 * r - 2.0e-6;
  s.walls.push_back(test::plane("x-", {1, 0, 0}, 0.0, wall_law()));
  s.walls.push_back(test::plane("x+", {-1, 0, 0}, -width, wall_law()));
  s.walls.push_back(test::plane("y-", {0, 1, 0}, 0.0, wall_law()));
  s.walls.push_back(test::plane("y+", {0, -1, 0}, -width, wall_law()));
  s.gravity = {};
  s.particles.add({0.5 * width, 0.5 * width, 0.0}, r, test::density);
  s.particles.angular_velocity[0] = {0.0, 0.0, 1.0e-3};
  return s;
}

TEST(DampedStability, ASphereInACornerIsStableBelow0536OfTheSingleContactLimitWithLaggedDashpots) {
  EXPECT_LT(spin_growth(corner(), 0.53, 20000), 1e-3);
  EXPECT_GT(spin_growth(corner(), 0.55, 20000), 1e3);
}

TEST(DampedStability, ASphereInASquareTubeIsStableBelow0395OfTheSingleContactLimitWithLaggedDashpots) {
  EXPECT_LT(spin_growth(tube(), 0.39, 20000), 1e-3);
  EXPECT_GT(spin_growth(tube(), 0.41, 20000), 1e3);
}

TEST(DampedStability, CentredWallDashpotsKeepTheCornerStableTo15OfTheLimit) {
  EXPECT_LT(spin_growth(corner(), 1.5, 20000, DashpotTiming::centred), 1e-3);
  EXPECT_GT(spin_growth(corner(), 1.6, 20000, DashpotTiming::centred), 1e3);
}

TEST(DampedStability, CentredWallDashpotsKeepTheTubeStableTo135OfTheLimit) {
  EXPECT_LT(spin_growth(tube(), 1.35, 20000, DashpotTiming::centred), 1e-3);
  EXPECT_GT(spin_growth(tube(), 1.40, 20000, DashpotTiming::centred), 1e3);
}

TEST(DampedStability, TheAutomaticStepsStayBelowTheCorner) {
  EXPECT_LT(default_time_step_safety(DashpotTiming::lagged), 0.536);
  EXPECT_LT(default_time_step_safety(DashpotTiming::centred), 1.5);
}

}  // namespace
}  // namespace drpack::verify_damped_stability
