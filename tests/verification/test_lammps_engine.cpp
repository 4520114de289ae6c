// The LAMMPS engine on the closed forms drpack's own engine is verified on (docs/verification.md):
// LAMMPS runs the contacts with the laws mapped as PEERS.md states, drpack reads the state back.
// Each test runs both engines and holds both to the same bands.
// - A sphere's normal impact on the floor: restitution exp(-pi beta / sqrt(1 - beta^2)) and
//   contact duration pi / (omega sqrt(1 - beta^2)), omega^2 = k / m (the wall's law).
// - Two equal spheres head on: the same restitution with m* = m / 2 (the pair law), and momentum
//   kept to rounding.
// - A sphere launched sliding on the floor rolls from t = 2 v0 / (7 mu g) at 5 v0 / 7 (the
//   tangential spring, friction and the spin LAMMPS integrates).
// - Free spheres stored out of their id order each follow their own line (LAMMPS's atoms are
//   drpack's particles by id).
// - A stage's end brings back the state a checkpoint brings (LAMMPS closes before rank 0 takes it),
//   and spheres sent to LAMMPS in chunks run as spheres sent at once.
// Skipped in a build without LAMMPS.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/engine/engine.hpp"
#ifdef DRPACK_HAVE_LAMMPS
#include "drpack/engine/lammps_engine.hpp"
#endif
#include "support/builders.hpp"

namespace drpack {
namespace {

class BothEngines : public ::testing::TestWithParam<EngineKind> {
 protected:
  void SetUp() override {
    if (GetParam() == EngineKind::lammps && !lammps_engine_available())
      GTEST_SKIP() << "built without LAMMPS";
    engine_ = make_engine(GetParam(), ::testing::TempDir() + "/drpack-verification-lammps.log");
  }
  void advance(SpecimenState& s, std::uint64_t steps) { engine_->advance(s, steps); }
  std::shared_ptr<Engine> engine_;
};

double closed_form_restitution(double beta) {
  return std::exp(-units::pi * beta / std::sqrt(1.0 - beta * beta));
}

TEST_P(BothEngines, NormalImpactOnTheFloorHasTheDampedOscillatorsRestitutionAndDuration) {
  SpecimenState s;
  const double r = 1.0e-3, kn = 1.0e7, beta = 0.5, v0 = 0.1;
  s.gravity = {};
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(kn, 4e6, 0.8, beta)));
  s.particles.add({0.0, 0.0, r + 1.0e-6}, r, test::density);
  s.particles.velocity[0] = {0, 0, -v0};
  set_time_step(s, 1.0e-8, DashpotTiming::centred);
  double t_in = -1, t_out = -1;
  for (int n = 0; n < 20000 && t_out < 0; ++n) {
    advance(s, 1);
    if (s.walls[0].contacts > 0 && t_in < 0) t_in = s.time - 0.5 * s.time_step;
    if (t_in >= 0 && s.walls[0].contacts == 0) t_out = s.time - 0.5 * s.time_step;
  }
  const double omega = std::sqrt(kn / s.particles.mass[0]);
  const double duration = units::pi / (omega * std::sqrt(1.0 - beta * beta));
  EXPECT_NEAR(s.particles.velocity[0].z / v0, closed_form_restitution(beta), 2e-3);
  EXPECT_NEAR(t_out - t_in, duration, 0.01 * duration);
}

TEST_P(BothEngines, HeadOnPairKeepsMomentumAndHasThePairLawsRestitution) {
  SpecimenState s;
  const double r = 1.0e-3, v0 = 0.1, beta = 0.5;
  s.gravity = {};
  s.particle_law = ContactLaw(test::contact(1.0e6, 4.0e5, 0.8, beta));
  s.particles.add({0.0, 0.0, 0.0}, r, test::density);
  s.particles.add({2.0 * r + 1.0e-6, 0.0, 0.0}, r, test::density);
  s.particles.velocity[0] = {v0 / 2, 0, 0};
  s.particles.velocity[1] = {-v0 / 2, 0, 0};
  set_time_step(s, 2.0e-8, DashpotTiming::centred);
  advance(s, 4000);  // contact lasts pi / (omega sqrt(1 - beta^2)) = 0.78 ms / 39 = 20 us
  const double rel = s.particles.velocity[1].x - s.particles.velocity[0].x;
  EXPECT_NEAR(rel / v0, closed_form_restitution(beta), 2e-3);
  EXPECT_NEAR(s.particles.velocity[0].x + s.particles.velocity[1].x, 0.0, 1e-12);
}

TEST_P(BothEngines, SphereSlidingOnTheFloorRollsAtFiveSevenths) {
  SpecimenState s;
  const double r = 2.0e-3, kn = 1.0e7, mu = 0.5, v0 = 0.5, g = 9.81;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(kn, 4e6, mu, 0.5)));
  s.particles.add({0, 0, r}, r, test::density);
  s.particles.position[0].z = r - s.particles.mass[0] * g / kn;  // at the static overlap
  s.particles.velocity[0] = {v0, 0, 0};
  set_time_step(s, 2.0e-7, DashpotTiming::centred);
  const double t_roll = 2.0 * v0 / (7.0 * mu * g);
  double t_stick = -1.0;
  while (s.time < 2.0 * t_roll) {
    advance(s, 50);  // 1e-5 s: 0.03 % of t_roll
    const double slip = s.particles.velocity[0].x - s.particles.angular_velocity[0].y * r;
    if (t_stick < 0 && slip < 1e-3 * v0) t_stick = s.time;
  }
  EXPECT_NEAR(t_stick, t_roll, 0.01 * t_roll);
  EXPECT_NEAR(s.particles.velocity[0].x, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
}

TEST_P(BothEngines, EverySphereKeepsItsIdentityWhateverItsPlaceInTheStore) {
  // Three free spheres, stored out of their id order, each on its own straight line.
  SpecimenState s;
  s.gravity = {};
  const Vec3 start[] = {{0.0, 0.0, 0.0}, {0.01, 0.0, 0.0}, {0.0, 0.01, 0.0}};
  const Vec3 speed[] = {{0.1, 0.0, 0.0}, {0.0, 0.2, 0.0}, {0.0, 0.0, -0.3}};
  for (int k = 0; k < 3; ++k) s.particles.add(start[k], 1.0e-3 * (k + 1), test::density, speed[k]);
  s.particles.id = {2, 0, 1};
  set_time_step(s, 1.0e-6, DashpotTiming::centred);
  advance(s, 1000);
  for (std::size_t i = 0; i < 3; ++i) {
    // The sphere of radius r_k started at start[k] with speed[k] (its radius says which it is).
    const int k = static_cast<int>(std::lround(s.particles.radius[i] / 1.0e-3)) - 1;
    const Vec3 expected = start[k] + speed[k] * 1.0e-3;
    EXPECT_NEAR(norm(s.particles.position[i] - expected), 0.0, 1e-12) << "sphere " << k;
    EXPECT_NEAR(norm(s.particles.velocity[i] - speed[k]), 0.0, 1e-12) << "sphere " << k;
  }
}

// The sphere's CN counts contacts within a tolerance. On the LAMMPS engine each rank sees the
// spheres of the others only as far as the neighbour skin beyond a contact, so a tolerance wider
// than the skin is refused there, by its key, once the particles are LAMMPS's; drpack's engine
// measures it.
TEST_P(BothEngines, ACnToleranceWiderThanTheSkinIsRefusedWhereRanksCannotSeeThatFar) {
  SpecimenState s;
  s.gravity = {};
  s.particles.add({0.0, 0.0, 0.0}, 1.0e-3, test::density);
  s.particles.add({2.1e-3, 0.0, 0.0}, 1.0e-3, test::density);
  set_time_step(s, 1.0e-6, DashpotTiming::centred);
  engine_->advance_walls_only(s, 10);
  PackingSumsRequest request;
  request.sphere = true;
  request.reach = 2.0e-3;
  request.measurement_sphere = {{1.0e-3, 0.0, 0.0}, 5.0e-3};
  request.cn_tolerance = 2.0 * s.skin;  // the pair's gap, 0.1 mm, is within it
  if (GetParam() == EngineKind::lammps) {
    try {
      engine_->measure(s, request);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "measurement.cn_tolerance_dmin") << e.what();
    }
  } else {
    EXPECT_EQ(engine_->measure(s, request).sphere.coordination_number, 1.0);
  }
}

// While LAMMPS holds the particles, the specimen keeps only what does not move (radii, masses,
// ids), so that rank 0 never holds the whole state beside its share of LAMMPS; a checkpoint brings
// the state back with LAMMPS open, and a stage's end, which closes LAMMPS first, brings back the
// same state. Eight spheres in a row on the floor of a box, sliding along y
// in turn, run for 2 ms.
SpecimenState sliding_row() {
  SpecimenState s = test::table1_box(0.02, 0.004, 0.01, 0.5);
  const double r = 1.0e-3;
  for (int k = 0; k < 8; ++k)
    s.particles.add({0.0015 + (2.0 * r - 1.0e-9) * k, 0.002, r - 1.0e-10}, r, test::density,
                    {0.0, k % 2 ? 1.0e-3 : -1.0e-3, 0.0});
  set_time_step(s, 2.0e-7, DashpotTiming::lagged);
  return s;
}

TEST_P(BothEngines, AStagesEndBringsBackTheStateACheckpointDoes) {
  SpecimenState s = sliding_row();
  engine_->advance_walls_only(s, 10000);
  if (GetParam() == EngineKind::lammps) {
    EXPECT_TRUE(s.particles.position.empty() && s.particles.velocity.empty() && s.particles.force.empty());
    EXPECT_TRUE(s.contacts.pairs.empty() && s.contacts.position_at_build.empty());
    EXPECT_EQ(s.particles.radius.size(), 8u);
    EXPECT_EQ(s.particles.mass.size(), 8u);
  }
  engine_->store_history(s);
  const ParticleStore checkpointed = s.particles;
  ASSERT_EQ(checkpointed.position.size(), 8u);
  engine_->advance_walls_only(s, 0);
  engine_->finish(s);
  ASSERT_EQ(s.particles.position.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(norm(s.particles.position[i] - checkpointed.position[i]), 0.0) << i;
    EXPECT_EQ(norm(s.particles.velocity[i] - checkpointed.velocity[i]), 0.0) << i;
    EXPECT_EQ(norm(s.particles.angular_velocity[i] - checkpointed.angular_velocity[i]), 0.0) << i;
  }
  EXPECT_EQ(s.particles.force.size(), 8u);                // drpack's, from the contacts where they stand
  EXPECT_GT(norm(s.particles.angular_velocity[1]), 0.0);  // the floor's friction spins them
  EXPECT_GT(s.walls[4].contacts, 0);                      // the floor's load, read before LAMMPS closed
}

#ifdef DRPACK_HAVE_LAMMPS
// At a stage's start the spheres go to LAMMPS in chunks, so that no rank holds more than one
// chunk's lists: in chunks of 3, the row above runs bitwise as it does sent at once.
TEST(LammpsEngineChunks, SpheresSentInChunksRunAsSpheresSentAtOnce) {
  LammpsEngine at_once(::testing::TempDir() + "/drpack-chunks-1.log"),
      in_threes(::testing::TempDir() + "/drpack-chunks-3.log", 3);
  SpecimenState a = sliding_row(), b = sliding_row();
  at_once.advance(a, 2000);
  in_threes.advance(b, 2000);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(norm(a.particles.position[i] - b.particles.position[i]), 0.0) << i;
    EXPECT_EQ(norm(a.particles.angular_velocity[i] - b.particles.angular_velocity[i]), 0.0) << i;
  }
  EXPECT_GT(norm(b.particles.angular_velocity[1]), 0.0);
}
#endif

INSTANTIATE_TEST_SUITE_P(Engines, BothEngines, ::testing::Values(EngineKind::drpack, EngineKind::lammps),
                         [](const auto& info) {
                           return info.param == EngineKind::lammps ? "lammps" : "drpack";
                         });

}  // namespace
}  // namespace drpack
