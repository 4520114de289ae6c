// Claim 6: the same inputs and thread count give bitwise the same trajectory.
#include <gtest/gtest.h>
#include <omp.h>

#include "drpack/core/rng.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

std::vector<Vec3> falling_pile(int threads) {
  omp_set_num_threads(threads);
  SpecimenState s;
  OwnEngine engine;
  s.particle_law = ContactLaw(test::contact(1.0e6, 4.0e5, 0.8, 0.5));
  test::add_box(s, 0.02, 0.02, 0.2, test::contact(1.0e7, 4.0e6, 0.8, 0.5));
  Rng rng(11);
  for (int i = 0; i < 400; ++i) {
    const Vec3 x{0.0025 + 0.004 * (i % 4), 0.0025 + 0.004 * ((i / 4) % 4), 0.003 + 0.004 * (i / 16)};
    s.particles.add(x + Vec3{rng.uniform(-4e-4, 4e-4), rng.uniform(-4e-4, 4e-4), 0}, 1.5e-3, test::density,
                    {0, 0, -0.8});
  }
  set_time_step(s, 1.0e-6, DashpotTiming::centred);
  engine.advance(s, 20000);
  return s.particles.position;
}

TEST(Reproducibility, SameInputsSameThreadsSamePositions) {
  // Threads take each other's chunks of work as they come free, so the chunks fall to the
  // threads differently in the two runs; three threads on a two-core machine make that likely.
  for (int threads : {1, 2, 3}) {
    const auto a = falling_pile(threads);
    const auto b = falling_pile(threads);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "particle " << i;
  }
}

}  // namespace
}  // namespace drpack
