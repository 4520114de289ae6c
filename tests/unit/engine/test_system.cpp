#include <gtest/gtest.h>

#include "drpack/core/error.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

System two_touching() {
  System s;
  s.gravity = {};
  s.set_particle_contact(test::contact(1e6, 4e5, 0.8, 0.5));
  s.particles.add({0, 0, 0}, 1e-3, test::density);
  s.particles.add({1.999e-3, 0, 0}, 1e-3, test::density, {0, 0.01, 0});
  s.set_time_step(1e-7);
  return s;
}

TEST(System, ContactHistorySurvivesNeighbourRebuilds) {
  System s = two_touching();
  s.run(10);
  const auto before = s.pair_history();
  ASSERT_EQ(before.size(), 1u);
  s.rebuild_neighbors();
  const auto after = s.pair_history();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].spring, before[0].spring);
}

TEST(System, ContactHistoryIsDroppedWhenTheContactOpens) {
  System s = two_touching();
  s.run(10);
  ASSERT_EQ(s.pair_history().size(), 1u);
  s.particles.position[1].x = 2.1e-3;  // apart, still within the skin
  s.compute_forces();
  EXPECT_TRUE(s.pair_history().empty());
}

TEST(System, RefusesAnUnstableTimeStepByHand) {
  System s = two_touching();
  try {
    s.set_time_step(10.0 * s.critical_time_step());
    FAIL() << "accepted an unstable step";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "time_step");
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
  }
}

TEST(System, StopsOnAnOverlapBeyondTheLimit) {
  System s = two_touching();
  s.particles.position[1].x = 1.4e-3;  // overlap 0.6 of a radius
  EXPECT_THROW(s.step(), SimulationError);
}

TEST(System, StopsOnANonFiniteVelocity) {
  System s = two_touching();
  s.particles.velocity[0].x = NAN;
  EXPECT_THROW(s.step(), SimulationError);
}

TEST(System, ChangingFrictionDuringARunTakesEffect) {
  System s = two_touching();
  ContactParams p = s.particle_contact();
  p.friction = 0.0;
  s.set_particle_contact(p);
  s.run(5);
  // No friction, no tangential force: nothing spins the spheres (n x F_n is round-off only).
  EXPECT_LT(norm(s.particles.angular_velocity[1]), 1e-15);
}

TEST(System, WallForceIsTheReactionOfTheParticles) {
  System s;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(1e7, 4e6, 0.8, 0.5)));
  s.particles.add({0, 0, 1e-3}, 1e-3, test::density);
  s.set_time_step(1e-7);
  s.run(30000);
  EXPECT_NEAR(s.walls[0].force.z, -s.particles.mass[0] * 9.81, 1e-6 * s.particles.mass[0] * 9.81);
  EXPECT_EQ(s.walls[0].contacts, 1);
}

}  // namespace
}  // namespace drpack
