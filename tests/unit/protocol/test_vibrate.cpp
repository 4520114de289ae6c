// The vibration table's surcharge models, wired as run_vibration uses them.
#include <gtest/gtest.h>

#include <cmath>

#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/vibrate.hpp"

namespace drpack {
namespace {

struct Table {
  SpecimenState specimen;
  Container box{0.05, 0.05, 0.15};
  Wall* floor = nullptr;
  Wall* platen = nullptr;
};

Table table_with_one_sphere() {
  Table t;
  ParticleStore p;
  p.add({0.025, 0.025, 0.002}, 2e-3, 2650.0);
  t.specimen = make_container_specimen(std::move(p), t.box, Material{}, EngineSettings{});
  place_platen(t.specimen, t.box);
  t.floor = find_wall(t.specimen, floor_wall);
  t.platen = find_wall(t.specimen, platen_wall);
  return t;
}

TEST(VibrationPlaten, RidingServoMovesWithTheFloor) {
  Table t = table_with_one_sphere();
  VibrationSettings v;
  v.platen = PlatenKind::riding_servo;
  t.platen->contacts = 3;
  t.platen->velocity_response = 3 * 20.0;  // N s/m: any positive response
  t.platen->force = t.platen->normal * (-v.servo.target_stress * t.platen->area);  // at the target
  const auto motion = platen_motion(t.specimen, t.box, *t.floor, v);
  const double dt = t.specimen.time_step;
  motion->advance(*t.platen, 0.0, dt);
  // Both move up at the table's peak speed A w at t = 0 (velocities along each wall's normal).
  const double peak = v.amplitude * 2.0 * M_PI * v.frequency;
  EXPECT_NEAR(t.platen->velocity * t.platen->normal.z, peak, 1e-12);
}

TEST(VibrationPlaten, DeadLoadWeighsTheTargetStress) {
  Table t = table_with_one_sphere();
  VibrationSettings v;
  v.platen = PlatenKind::dead_load;
  const auto motion = platen_motion(t.specimen, t.box, *t.floor, v);
  // Carried by exactly sigma A, it keeps its velocity; with nothing below, it falls at g.
  t.platen->force = t.platen->normal * (-v.servo.target_stress * t.box.lx * t.box.ly);
  motion->advance(*t.platen, 0.0, 1e-6);
  EXPECT_NEAR(t.platen->velocity, 0.0, 1e-15);
  t.platen->force = {};
  motion->advance(*t.platen, 0.0, 1e-6);
  EXPECT_NEAR(t.platen->velocity, 9.81e-6, 1e-12);
}

// The default: the dead weight riding with the table. Carried by exactly sigma A it moves with the
// floor; with nothing below it falls at g relative to the floor, whatever the floor does.
TEST(VibrationPlaten, RidingDeadLoadRidesWithTheFloorAndWeighsTheTargetStress) {
  Table t = table_with_one_sphere();
  const VibrationSettings v;
  ASSERT_EQ(v.platen, PlatenKind::riding_dead_load);
  const auto motion = platen_motion(t.specimen, t.box, *t.floor, v);
  const double omega = 2.0 * M_PI * v.frequency, dt = 1e-6;
  const auto table = [&](double time) { return -v.amplitude * omega * std::cos(omega * time); };  // along -z
  t.platen->velocity = table(0.0);
  t.platen->force = t.platen->normal * (-v.servo.target_stress * t.box.lx * t.box.ly);
  for (int k = 1; k <= 1000; ++k) motion->advance(*t.platen, k * dt, dt);
  EXPECT_NEAR(t.platen->velocity, table(1000 * dt), 1e-12);
  t.platen->force = {};
  motion->advance(*t.platen, 1001 * dt, dt);
  EXPECT_NEAR(t.platen->velocity - table(1001 * dt), 9.81 * dt, 1e-12);
}

}  // namespace
}  // namespace drpack
