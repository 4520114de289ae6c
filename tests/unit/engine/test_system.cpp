#include <gtest/gtest.h>

#include <omp.h>

#include <map>

#include "drpack/core/error.hpp"
#include "drpack/core/rng.hpp"
#include "drpack/physics/contact_geometry.hpp"
#include "support/builders.hpp"
#include "support/small_box.hpp"

namespace drpack {
namespace {

SpecimenState two_touching() {
  SpecimenState s;
  s.gravity = {};
  s.particle_law = ContactLaw(test::contact(1e6, 4e5, 0.8, 0.5));
  s.particles.add({0, 0, 0}, 1e-3, test::density);
  s.particles.add({1.999e-3, 0, 0}, 1e-3, test::density, {0, 0.01, 0});
  set_time_step(s, 1e-7, DashpotTiming::centred);
  return s;
}

TEST(OwnEngine, ContactHistorySurvivesNeighbourRebuilds) {
  SpecimenState s = two_touching();
  OwnEngine engine;
  engine.advance(s, 10);
  const auto before = engine.history().pairs;
  ASSERT_EQ(before.size(), 1u);
  engine.rebuild_neighbors(s);
  const auto after = engine.history().pairs;
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].spring, before[0].spring);
}

TEST(OwnEngine, ContactHistoryIsDroppedWhenTheContactOpens) {
  SpecimenState s = two_touching();
  OwnEngine engine;
  engine.advance(s, 10);
  ASSERT_EQ(engine.history().pairs.size(), 1u);
  s.particles.position[1].x = 2.1e-3;  // apart, still within the skin
  engine.compute_forces(s);
  EXPECT_TRUE(engine.history().pairs.empty());
}

TEST(SpecimenState, RefusesAnUnstableTimeStepByHand) {
  SpecimenState s = two_touching();
  try {
    set_time_step(s, 10.0 * critical_time_step(s), DashpotTiming::centred);
    FAIL() << "accepted an unstable step";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "time_step");
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
  }
}

TEST(OwnEngine, StopsOnAnOverlapBeyondTheLimit) {
  SpecimenState s = two_touching();
  OwnEngine engine;
  s.particles.position[1].x = 1.4e-3;  // overlap 0.6 of a radius
  EXPECT_THROW(engine.advance(s, 1), SimulationError);
}

TEST(OwnEngine, StopsOnANonFiniteVelocity) {
  SpecimenState s = two_touching();
  OwnEngine engine;
  s.particles.velocity[0].x = NAN;
  EXPECT_THROW(engine.advance(s, 1), SimulationError);
}

TEST(OwnEngine, ChangingFrictionDuringARunTakesEffect) {
  SpecimenState s = two_touching();
  OwnEngine engine;
  ContactParams p = s.particle_law.params();
  p.friction = 0.0;
  s.particle_law = ContactLaw(p);
  engine.advance(s, 5);
  // No friction, no tangential force: nothing spins the spheres (n x F_n is round-off only).
  EXPECT_LT(norm(s.particles.angular_velocity[1]), 1e-15);
}

TEST(OwnEngine, WallForceIsTheReactionOfTheParticles) {
  SpecimenState s;
  OwnEngine engine;
  s.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(1e7, 4e6, 0.8, 0.5)));
  s.particles.add({0, 0, 1e-3}, 1e-3, test::density);
  set_time_step(s, 1e-7, DashpotTiming::centred);
  engine.advance(s, 30000);
  EXPECT_NEAR(s.walls[0].force.z, -s.particles.mass[0] * 9.81, 1e-6 * s.particles.mass[0] * 9.81);
  EXPECT_EQ(s.walls[0].contacts, 1);
}

// The batched, multi-threaded pair loop (gather, SIMD law, scatter, spill buffers) against the
// plainest possible sum: every pair and every wall through the scalar law, in O(N^2).
class ForceSum : public ::testing::TestWithParam<int> {};

SpecimenState jittered_overlapping_block() {
  SpecimenState s = test::table1_box(0.01586, 0.01586, 0.03, 0.3);
  Rng rng(7);
  for (int ix = 0; ix < 8; ++ix)
    for (int iy = 0; iy < 8; ++iy)
      for (int iz = 0; iz < 8; ++iz) {
        const Vec3 x{1e-3 + 1.98e-3 * ix + rng.uniform(-5e-5, 5e-5),
                     1e-3 + 1.98e-3 * iy + rng.uniform(-5e-5, 5e-5),
                     1e-3 + 1.98e-3 * iz + rng.uniform(-5e-5, 5e-5)};
        const std::size_t i =
            s.particles.add(x, rng.uniform(0.98e-3, 1.02e-3), test::density,
                            {rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)});
        s.particles.angular_velocity[i] = {rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50)};
      }
  set_time_step(s, 3e-7, DashpotTiming::centred);
  return s;
}

using Springs = std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3>;  // (i, j) or (wall, i)

void expect_brute_force_sum(const SpecimenState& s, const Springs& springs, const Springs& wall_springs) {
  const ParticleStore& p = s.particles;
  const std::size_t n = p.size();
  std::vector<Vec3> f(n), t(n);
  const LinearSpringDashpot law(s.particle_law.params());
  std::size_t contacts = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const ContactGeometry g = sphere_sphere(p.position[i], p.radius[i], p.position[j], p.radius[j]);
      if (g.overlap <= 0.0) continue;
      ++contacts;
      const auto it = springs.find({i, j});
      Vec3 spring = it == springs.end() ? Vec3{} : it->second;
      const Vec3 v = contact_relative_velocity(g, p.velocity[i], p.angular_velocity[i], p.velocity[j],
                                               p.angular_velocity[j]);
      const ContactResult c =
          law.evaluate(g, v, std::sqrt(p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j])), spring, s.time_step);
      f[i] += c.force, f[j] -= c.force;
      t[i] += cross(g.normal, c.force) * g.arm_i, t[j] += cross(g.normal, c.force) * g.arm_j;
    }
  for (std::uint32_t wi = 0; wi < s.walls.size(); ++wi)
    for (std::uint32_t i = 0; i < n; ++i) {
      const Wall& w = s.walls[wi];
      const ContactGeometry g = sphere_plane(p.position[i], p.radius[i], w.normal, w.offset);
      if (g.overlap <= 0.0) continue;
      const auto it = wall_springs.find({wi, i});
      Vec3 spring = it == wall_springs.end() ? Vec3{} : it->second;
      const Vec3 v = contact_relative_velocity(g, p.velocity[i], p.angular_velocity[i], {}, {});
      const ContactResult c = w.law.evaluate(g, v, std::sqrt(p.mass[i]), p.radius[i], spring, s.time_step);
      f[i] += c.force;
      t[i] += cross(g.normal, c.force) * g.arm_i;
    }
  ASSERT_GT(contacts, 500u);  // a real multi-contact packing
  double scale_f = 0, scale_t = 0;
  for (std::size_t i = 0; i < n; ++i)
    scale_f = std::max(scale_f, norm(f[i])), scale_t = std::max(scale_t, norm(t[i]));
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_LT(norm(p.force[i] - f[i]), 1e-12 * scale_f) << i;
    ASSERT_LT(norm(p.torque[i] - t[i]), 1e-12 * scale_t) << i;
  }
}

// The seam between the specimen and its engine: a specimen handed back (store_history) and
// advanced by a fresh engine goes on bitwise as the one that kept its engine, through several
// list rebuilds. Without the springs of its history it would not (checked by breaking it once).
TEST(OwnEngine, AFreshEngineGoesOnFromTheStoredHistoryBitwise) {
  const test::OneThread one_thread;
  SpecimenState kept = jittered_overlapping_block();
  kept.skin = 2e-5;  // lists rebuilt every few hundred steps, so the rebuilds' timing is tested
  OwnEngine engine;
  engine.advance(kept, 300);
  engine.store_history(kept);
  ASSERT_FALSE(kept.contacts.pairs.empty());
  SpecimenState handed = kept;
  OwnEngine fresh;
  engine.advance(kept, 700);
  fresh.advance(handed, 700);
  EXPECT_EQ(kept.particles.position, handed.particles.position);
  EXPECT_EQ(kept.particles.angular_velocity, handed.particles.angular_velocity);
  EXPECT_EQ(handed.steps, kept.steps);
  EXPECT_GT(fresh.neighbor_rebuilds(), 1u);
}

// The contact reports read a specimen as it is: with no history (no engine ever ran it) the
// springs are zero and the lists are built where the particles stand, none moved; with no
// particles there is nothing to report.
TEST(ContactReports, ReadASpecimenWithoutHistoryOrParticlesAndLeaveItAsItIs) {
  const SpecimenState s = two_touching();
  const std::vector<Vec3> before = s.particles.position;
  const std::vector<ContactForce> forces = contact_forces(s);
  ASSERT_EQ(forces.size(), 1u);
  EXPECT_LT(forces[0].force.x, 0.0);  // on the first sphere, pushed away from the second
  EXPECT_GT(elastic_energy(s), 0.0);
  EXPECT_EQ(s.particles.position, before);
  SpecimenState empty;
  empty.walls.push_back(test::plane("floor", {0, 0, 1}, 0.0, test::contact(1e7, 4e6, 0.8, 0.5)));
  EXPECT_TRUE(contact_forces(empty).empty());
  EXPECT_EQ(elastic_energy(empty), 0.0);
}

TEST_P(ForceSum, PairLoopEqualsTheBruteForceSumOfTheScalarLaw) {
  omp_set_num_threads(GetParam());
  SpecimenState s = jittered_overlapping_block();
  OwnEngine engine;
  s.gravity = {};
  engine.compute_forces(s);  // sorts the particles into cell order: the reference reads them after
  expect_brute_force_sum(s, {}, {});
  // Again with the springs the first evaluation left.
  Springs springs, wall_springs;
  const ContactHistory history = engine.history();
  for (const auto& h : history.pairs) springs[{h.i, h.j}] = h.spring;
  for (const auto& h : history.walls) wall_springs[{h.wall, h.i}] = h.spring;
  ASSERT_GT(springs.size(), 500u);
  ASSERT_GT(wall_springs.size(), 10u);
  engine.compute_forces(s);
  expect_brute_force_sum(s, springs, wall_springs);
  omp_set_num_threads(1);
}

INSTANTIATE_TEST_SUITE_P(Threads, ForceSum, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace drpack
