#include <gtest/gtest.h>

#include "drpack/core/error.hpp"
#include "drpack/protocol/generate.hpp"

namespace drpack {
namespace {

Grading u153() {
  return Grading(read_grading_csv(DRPACK_SOURCE_DIR "/data/grading-U153.csv"),
                 GradingInterpolation::log_size);
}

TEST(Placement, ReachesTheInitialPorosityWithoutOverlaps) {
  const Container box{0.05, 0.05, 0.15};
  const ParticleStore p = place_spheres(u153(), box, 2650.0, {});
  const double porosity = 1.0 - p.solid_volume() / (box.lx * box.ly * box.lz);
  EXPECT_NEAR(porosity, 0.8, 0.002);  // the last sphere overshoots by at most its own volume
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    ASSERT_TRUE(x.x >= r && x.x <= box.lx - r && x.y >= r && x.y <= box.ly - r && x.z >= r &&
                x.z <= box.lz - r)
        << i;
    for (std::size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GE(norm(p.position[j] - x), r + p.radius[j]) << i << " overlaps " << j;
  }
  for (std::size_t i = 1; i < p.size(); ++i) ASSERT_LE(p.radius[i], p.radius[i - 1]);  // largest first
}

TEST(Placement, SameSeedSameSpheresOtherSeedOthers) {
  const Container box{0.03, 0.03, 0.09};
  PlacementSettings s;
  const ParticleStore a = place_spheres(u153(), box, 2650.0, s);
  const ParticleStore b = place_spheres(u153(), box, 2650.0, s);
  s.seed = 2;
  const ParticleStore c = place_spheres(u153(), box, 2650.0, s);
  EXPECT_EQ(a.position, b.position);
  EXPECT_NE(a.position, c.position);
}

std::string refusal(const Container& box, double porosity) {
  PlacementSettings s;
  s.initial_porosity = porosity;
  s.max_attempts_per_sphere = 2000;
  try {
    place_spheres(u153(), box, 2650.0, s);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(placed)";
}

TEST(Placement, RefusesImpossibleTargetsClearly) {
  EXPECT_EQ(refusal({0.05, 0.05, 0.15}, 0.5),
            "placement.initial_porosity");                      // too dense for random placement
  EXPECT_EQ(refusal({0.005, 0.05, 0.15}, 0.8), "container.x");  // smaller than d_max
  EXPECT_EQ(refusal({0.05, 0.05, 0.15}, 1.0), "placement.initial_porosity");
  // 0.71 is below the up-front limit but, in a box barely wider than d_max, stalls: an error, not a hang.
  EXPECT_EQ(refusal({0.0066, 0.0066, 0.02}, 0.71), "placement.initial_porosity");
}

}  // namespace
}  // namespace drpack
