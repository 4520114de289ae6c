// Claim 5: without damping and friction, 1000 spheres bouncing in a closed box under gravity keep
// their total energy (kinetic + gravitational + elastic) within 1e-3 over 1e5 steps.
#include <gtest/gtest.h>

#include "drpack/core/rng.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

TEST(EnergyConservation, ElasticFrictionlessGasInClosedBox) {
  SpecimenState s;
  OwnEngine engine;
  const ContactParams elastic = test::contact(1.0e6, 4.0e5, 0.0, 0.0);
  s.particle_law = ContactLaw(elastic);
  const double lx = 0.04, ly = 0.04, lz = 0.04, spacing = 4.0e-3;
  test::add_box(s, lx, ly, lz, test::contact(1.0e7, 4.0e6, 0.0, 0.0));
  Rng rng(7);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const Vec3 x{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
        const Vec3 v{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)};
        s.particles.add(x, rng.uniform(1.2e-3, 1.8e-3), test::density, v);
      }
  set_time_step(s, 0.1 * critical_time_step(s), DashpotTiming::centred);
  engine.compute_forces(s);
  const double e0 = kinetic_energy(s) + potential_energy(s) + engine.elastic_energy(s);
  double worst = 0.0;
  for (int block = 0; block < 100; ++block) {
    engine.advance(s, 1000);
    const double e = kinetic_energy(s) + potential_energy(s) + engine.elastic_energy(s);
    worst = std::max(worst, std::fabs(e - e0) / std::fabs(e0));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(engine.neighbor_rebuilds(), 10u);  // the gas really moved and the lists were rebuilt
}

}  // namespace
}  // namespace drpack
