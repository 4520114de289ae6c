#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>

#include "drpack/core/error.hpp"
#include "drpack/engine/own_engine.hpp"
#include "drpack/physics/dead_load_platen.hpp"
#include "drpack/physics/servo_platen.hpp"
#include "drpack/physics/wall.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

// docs/architecture.md's recipe "Add a wall kind", followed once: a motion of the test's own that
// drives the lid into the domain until the load it reads back reaches a limit, then holds it there.
class PressUntil final : public WallMotion {
 public:
  PressUntil(double speed, double load) : speed_(speed), load_(load) {}
  void advance(Wall& wall, double, double dt) const override {
    wall.velocity = -dot(wall.force, wall.normal) < load_ ? speed_ : 0.0;
    wall.offset += wall.velocity * dt;
  }

 private:
  double speed_, load_;
};

TEST(WallKind, AMotionOfItsOwnMovesTheWallAndReadsItsLoad) {
  const ContactParams law = test::contact(1e7, 4e6, 0.5, 0.5);
  const double r = 1.5e-3, limit = 0.05;
  SpecimenState s;
  OwnEngine engine;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, law));
  s.walls.push_back(test::plane("lid", {0, 0, -1}, -(2 * r + 1e-6), law));
  s.walls[1].motion = std::make_shared<PressUntil>(1e-3, limit);
  s.particles.add({0.0, 0.0, r}, r, test::density);
  set_time_step(s, 1e-6, DashpotTiming::centred);
  engine.advance(s, 3000);  // 1 um at 1 mm/s take 1 000 steps
  const Wall& lid = s.walls[1];
  EXPECT_EQ(lid.velocity, 0.0);  // it stopped
  EXPECT_EQ(lid.contacts, 1);
  const double load = -dot(lid.force, lid.normal);
  EXPECT_GE(load, limit);
  EXPECT_LT(load, 2.0 * limit);   // at the step the limit was passed, not far beyond
  EXPECT_LT(-lid.offset, 2 * r);  // the sphere is squeezed between floor and lid
}

TEST(SinusoidalMotion, PositionAndVelocityFollowTheSine) {
  Wall w = test::plane("floor", {0, 0, 1}, 0.0, test::contact(1e7, 4e6, 0.8, 0.5));
  const SinusoidalMotion table(0.0, 0.64e-3, 60.0, 0.0);
  const double t = 1.0 / 240.0;  // a quarter period
  table.advance(w, t, 1e-6);
  EXPECT_NEAR(w.offset, 0.64e-3, 1e-15);
  EXPECT_NEAR(w.velocity, 0.0, 1e-12);
  table.advance(w, 0.0, 1e-6);
  EXPECT_NEAR(w.velocity, 0.64e-3 * 2 * M_PI * 60, 1e-12);
}

TEST(ConstantVelocityMotion, MovesAlongTheNormal) {
  Wall w = test::plane("lid", {0, 0, -1}, -0.3, test::contact(1e7, 4e6, 0.8, 0.5));
  ConstantVelocityMotion(0.5).advance(w, 1e-3, 1e-3);
  EXPECT_NEAR(w.offset, -0.3 + 0.5e-3, 1e-15);
}

TEST(ServoPlaten, ApproachesWhenFreePushesWhenUnderloadedBacksOffWhenOverloaded) {
  Wall w = test::plane("platen", {0, 0, -1}, -0.1, test::contact(1e7, 4e6, 0.8, 0.5));
  w.area = 0.01;
  ServoSettings s;
  s.target_stress = 14e3;
  s.max_speed = 0.1;
  const ServoPlatenMotion servo(s);
  EXPECT_DOUBLE_EQ(servo.commanded_velocity(w), 0.1);  // nothing touches: approach
  w.contacts = 10;
  w.velocity_response = 10 * (1e7 * 1e-6 + 2 * 0.5 * std::sqrt(1e-4 * 1e7));
  w.force = {0, 0, 70.0};  // 7 kPa up on the platen: too little
  EXPECT_GT(servo.commanded_velocity(w), 0.0);
  w.force = {0, 0, 280.0};  // 28 kPa: too much
  EXPECT_LT(servo.commanded_velocity(w), 0.0);
  w.force = {0, 0, 1e9};
  EXPECT_DOUBLE_EQ(servo.commanded_velocity(w), -0.1);  // capped
  w.force = {0, 0, 140.0};
  EXPECT_NEAR(servo.commanded_velocity(w), 0.0, 1e-15);
}

TEST(ServoPlaten, GainCountsEachGrainsDashpotSoOneStepDoesNotOvershoot) {
  // A platen on three grains of 1, 4 and 8 mm, 512 times apart in mass: one step at the
  // commanded velocity must change the force they put on it by `relaxation` of the stress error,
  // each contact's spring and dashpot counted (the dashpots differ 23-fold).
  const ContactParams wall_law = test::contact(1e7, 4e6, 0.8, 0.5);
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  s.particle_law = ContactLaw(test::contact(1e6, 4e5, 0.5, 0.5));
  const double top = 0.02, dt = 1e-7;
  for (const auto& [x, r] : {std::pair{0.0, 0.5e-3}, {0.01, 2e-3}, {0.03, 4e-3}})
    s.particles.add({x, 0, top - r + 1e-6}, r, test::density);
  s.walls.push_back(test::plane("platen", {0, 0, -1}, -top, wall_law));
  Wall& w = s.walls[0];
  w.area = 1e-4;
  set_time_step(s, dt, DashpotTiming::centred);
  engine.compute_forces(s);
  ASSERT_EQ(w.contacts, 3);
  ServoSettings set;
  set.max_speed = 1e3;
  const double v = ServoPlatenMotion(set).commanded_velocity(w);
  double change = 0.0;  // each contact's normal force one step later, the grains held still
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double m = s.particles.mass[i];
    change += 1e7 * v * dt + 2 * 0.5 * std::sqrt(m * 1e7) * v;
  }
  EXPECT_NEAR(change / w.area, set.relaxation * (set.target_stress - w.normal_stress()),
              1e-9 * set.target_stress);
}

TEST(DeadLoadPlaten, FallsFreelyThenRestsWhereTheBedCarriesItsWeight) {
  // A 14.27 kg platen (14 kPa on 0.01 m2 under g = 9.81) with nothing below falls at g ...
  Wall w = test::plane("platen", {0, 0, -1}, -0.1, test::contact(1e7, 4e6, 0.8, 0.5));
  const double mass = 14.0e3 * 0.01 / 9.81, dt = 1e-6;
  const DeadLoadMotion load(mass, 9.81, 1e3);
  for (int k = 0; k < 1000; ++k) load.advance(w, (k + 1) * dt, dt);
  EXPECT_NEAR(w.velocity, 9.81 * 1000 * dt, 1e-12);                       // along the normal: downwards
  EXPECT_NEAR(-w.offset, 0.1 - 9.81 * dt * dt * 1000 * 1001 / 2, 1e-12);  // semi-implicit Euler
  // ... and a bed pushing back with exactly its weight leaves its velocity unchanged.
  w.force = {0, 0, mass * 9.81};
  const double v = w.velocity;
  load.advance(w, 0.0, dt);
  EXPECT_NEAR(w.velocity, v, 1e-15);
  w.force = {0, 0, 1e12};  // and its speed is capped
  load.advance(w, 0.0, dt);
  EXPECT_DOUBLE_EQ(w.velocity, -1e3);
  EXPECT_THROW(DeadLoadMotion(0.0, 9.81, 1.0), InputError);
}

// What a motion presses its wall on the bed with (the LAMMPS engine bounds a new contact's force
// within a block by a tenth of it): a servo's target stress over the wall's area, a dead load's
// weight along the normal, nothing for a prescribed motion.
TEST(WallKind, HeldLoadIsTheTargetStressTimesTheAreaOrTheWeight) {
  Wall w = test::plane("platen", {0, 0, -1}, -0.1, test::contact(1e7, 4e6, 0.8, 0.5));
  w.area = 0.01;
  ServoSettings set;
  set.target_stress = 14.0e3;
  EXPECT_DOUBLE_EQ(ServoPlatenMotion(set).held_load(w), 140.0);
  EXPECT_DOUBLE_EQ(DeadLoadMotion(14.27, 9.81, 1.0).held_load(w), 14.27 * 9.81);
  EXPECT_EQ(SinusoidalMotion(0.0, 0.64e-3, 60.0, 0.0).held_load(w), 0.0);
}

TEST(ServoPlaten, RidesWithTheTableAndCorrectsOnlyTheStress) {
  Wall w = test::plane("platen", {0, 0, -1}, -0.1, test::contact(1e7, 4e6, 0.8, 0.5));
  w.area = 0.01;
  w.contacts = 10;
  w.velocity_response = 10 * (1e7 * 1e-6 + 2 * 0.5 * std::sqrt(1e-4 * 1e7));
  w.force = {0, 0, 140.0};  // exactly the 14 kPa target: the servo asks for nothing
  const ServoPlatenMotion riding(ServoSettings{}, [](double t) { return 0.2 * t; });
  riding.advance(w, 0.5, 1e-6);
  EXPECT_NEAR(w.velocity, 0.1, 1e-12);
  EXPECT_NEAR(w.offset, -0.1 + 0.1 * 1e-6, 1e-15);
  w.force = {0, 0, 70.0};  // too little: it also closes in
  riding.advance(w, 0.5, 1e-6);
  EXPECT_GT(w.velocity, 0.1);
}

}  // namespace
}  // namespace drpack
