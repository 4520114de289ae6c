#include <gtest/gtest.h>

#include <cmath>

#include "drpack/analysis/core_porosity.hpp"
#include "drpack/analysis/porosity_profile.hpp"
#include "drpack/analysis/relative_density.hpp"
#include "drpack/core/error.hpp"
#include "drpack/core/rng.hpp"

namespace drpack {
namespace {

// Touching unit spheres (diameter 1) on a simple cubic lattice of spacing 1, each site filled
// with probability q, independently: the core porosity's variance is then known exactly,
// q (1 - q) sum_i v_i^2 / V^2, with v_i the part of sphere i inside the region.
struct BernoulliLattice {
  std::vector<Vec3> sites;
  std::vector<double> part;  // volume of each site's sphere inside the region
};

BernoulliLattice lattice_around(const Box3& region) {
  BernoulliLattice l;
  for (int i = -1; i <= 13; ++i)
    for (int j = -1; j <= 13; ++j)
      for (int k = -1; k <= 13; ++k) {
        const Vec3 c{i + 0.5, j + 0.5, k + 0.5};
        const double v = sphere_box_volume(c, 0.5, region);
        if (v > 0.0) l.sites.push_back(c), l.part.push_back(v);
      }
  return l;
}

TEST(CorePorosity, StandardErrorRecoversAKnownVariance) {
  // Blocks 4 sphere diameters wide. A sphere cut by a block face is shared by two blocks, which
  // correlates neighbours and makes the batch-means variance low: in this model by 7 % at 4
  // diameters, 15 % at 3 and 23 % at 2 (300 sets each; docs/RESULTS.md discusses the real core,
  // whose blocks are 2 d_max, about 2.7 median diameters of U153).
  const Box3 region{{0.3, 0.2, 0.1}, {12.3, 12.2, 12.1}};
  const BlockLayout layout = block_layout(region, 4.0);
  ASSERT_EQ(layout.count(), 27);
  const BernoulliLattice l = lattice_around(region);
  const double q = 0.55;
  double known = 0.0;
  for (double v : l.part) known += q * (1 - q) * v * v;
  known /= region.volume() * region.volume();
  Rng rng(11);
  double sum = 0, sum_sq = 0, se2 = 0;
  const int sets = 150;
  for (int s = 0; s < sets; ++s) {
    std::vector<Vec3> x;
    for (const Vec3& c : l.sites)
      if (rng.uniform() < q) x.push_back(c);
    const std::vector<double> r(x.size(), 0.5);
    const CoreMeasurement m = measure_core(x, r, {}, region, layout);
    sum += m.porosity.value;
    sum_sq += m.porosity.value * m.porosity.value;
    se2 += m.porosity.standard_error * m.porosity.standard_error / sets;
  }
  const double spread2 = (sum_sq - sum * sum / sets) / (sets - 1);
  EXPECT_NEAR(spread2 / known, 1.0, 0.3);  // the synthetic packing is what it claims (150 sets: +-12 %)
  // The estimator sees that variance from one specimen: 0.93 here, +-0.02 from the 150 sets.
  EXPECT_NEAR(se2 / known, 0.93, 0.06);
}

TEST(CorePorosity, ValueIsTheMeanOfItsBlocksAndExactOnALattice) {
  std::vector<Vec3> x;
  for (int i = -1; i <= 12; ++i)
    for (int j = -1; j <= 12; ++j)
      for (int k = -1; k <= 12; ++k) x.push_back({i + 0.5, j + 0.5, k + 0.5});
  const std::vector<double> r(x.size(), 0.5);
  const Box3 region{{0.37, 1.21, 2.05}, {8.37, 9.21, 10.05}};  // whole cells, cut anywhere
  const CoreMeasurement m = measure_core(x, r, {}, region, block_layout(region, 4.0));
  EXPECT_NEAR(m.porosity.value, 1.0 - M_PI / 6.0, 1e-9);
  double mean = 0.0;
  for (double p : m.block_porosity) mean += p / m.block_porosity.size();
  EXPECT_NEAR(mean, m.porosity.value, 1e-12);
  EXPECT_NEAR(m.porosity.standard_error, 0.0, 1e-9);  // every block of whole cells is the same
  EXPECT_EQ(m.particles, 8u * 8u * 8u);
}

TEST(CorePorosity, CovarianceOfAStateWithItselfIsItsVariance) {
  Rng rng(3);
  std::vector<Vec3> x;
  for (int i = 0; i < 3000; ++i) x.push_back({rng.uniform(0, 12), rng.uniform(0, 12), rng.uniform(0, 12)});
  const std::vector<double> r(x.size(), 0.4);
  const Box3 region{{1, 1, 1}, {11, 11, 11}};
  const CoreMeasurement a = measure_core(x, r, {}, region, block_layout(region, 3.0));
  EXPECT_NEAR(porosity_covariance(a, a), a.porosity.standard_error * a.porosity.standard_error, 1e-15);
  CoreMeasurement other = a;
  other.layout.nx += 1;
  EXPECT_EQ(porosity_covariance(a, other), 0.0);  // blocks that cannot be paired: independent
}

// A 4 x 4 x 4 box of unit blocks, one sphere in each: radius 0.3 in the blocks at a side wall, the
// floor or the top, 0.4 inside. Each group of blocks is uniform, so the bulk's error is zero: the
// wall layers' difference is in every specimen, not noise. One inside sphere made smaller gives
// its group (the 8 inside blocks) a spread, and the error is that group's share of it.
TEST(BulkPorosity, StandardErrorCountsTheScatterWithinEachGroupOfBlocks) {
  const Box3 region{{0, 0, 0}, {4, 4, 4}};
  const BlockLayout layout{4, 4, 4};
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const bool boundary = i == 0 || i == 3 || j == 0 || j == 3 || k == 0 || k == 3;
        x.push_back({i + 0.5, j + 0.5, k + 0.5});
        r.push_back(boundary ? 0.3 : 0.4);
      }
  EXPECT_NEAR(bulk_standard_error(x, r, region, layout, true), 0.0, 1e-15);
  // In a periodic cell the sides are no walls: the blocks at them join the inside ones, whose
  // spread is then real.
  EXPECT_GT(bulk_standard_error(x, r, region, layout, false), 1e-3);

  const std::size_t inside = static_cast<std::size_t>((1 * 4 + 1) * 4 + 1);  // block (1, 1, 1)
  r[inside] = 0.35;
  const double step =
      4.0 / 3.0 * M_PI * (std::pow(0.4, 3) - std::pow(0.35, 3));  // its porosity rises by this
  const double n_g = 8.0, n = 64.0;
  const double variance = step * step * (n_g - 1.0) / (n_g * n_g) * n_g / (n_g - 1.0);  // sample variance
  EXPECT_NEAR(bulk_standard_error(x, r, region, layout, true), (n_g / n) * std::sqrt(variance / n_g), 1e-12);
}

// The core's CN is the mean over its centres; its error the spread of the blocks' means: two
// blocks with means 3 (CN 2 and 4) and 6 give (6 - 3) / 2 = 1.5.
TEST(CorePorosity, CoordinationNumberErrorIsTheSpreadOfTheBlocksMeans) {
  const Box3 region{{0, 0, 0}, {2, 1, 1}};
  const std::vector<Vec3> x{{0.3, 0.5, 0.5}, {0.7, 0.5, 0.5}, {1.5, 0.5, 0.5}};
  const std::vector<double> r{0.1, 0.1, 0.1};
  const std::vector<int> cn{2, 4, 6};
  const CoreMeasurement m = measure_core(x, r, cn, region, {2, 1, 1});
  EXPECT_DOUBLE_EQ(m.coordination_number, 4.0);
  EXPECT_NEAR(m.coordination_number_se, 1.5, 1e-12);
  EXPECT_TRUE(std::isnan(measure_core(x, r, {}, region, {2, 1, 1}).coordination_number_se));  // no contacts
}

TEST(CoreRegion, InsetsEveryFaceAndRefusesAnEmptyCore) {
  const Box3 c = core_region({0.05, 0.06, 0.3}, 0.08, 0.01);
  EXPECT_DOUBLE_EQ(c.lo.x, 0.01);
  EXPECT_DOUBLE_EQ(c.hi.y, 0.05);
  EXPECT_DOUBLE_EQ(c.hi.z, 0.07);
  try {
    core_region({0.05, 0.05, 0.3}, 0.015, 0.01);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "measurement.core_margin_dmax");
  }
}

TEST(PorosityProfile, LayersOfALatticeAndTheWallLayerOfAFilledBox) {
  std::vector<Vec3> x;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) x.push_back({i + 0.5, j + 0.5, k + 0.5});
  const std::vector<double> r(x.size(), 0.5);
  // Layers one lattice period thick hold the lattice's porosity whatever the box around them.
  for (const auto& l : height_profile(x, r, {8, 8, 8}, 8.0, 1.0)) EXPECT_NEAR(l.porosity, 1 - M_PI / 6, 1e-9);
  for (const auto& l : wall_distance_profile(x, r, {8, 8, 8}, 1.0, 7.0, 1.0))
    EXPECT_NEAR(l.porosity, 1 - M_PI / 6, 1e-9);
  // Quarter-period layers see the lattice's structure: the layer at the centres' height is denser
  // than the one where the spheres touch, and the profile is symmetric about each centre.
  const auto quarter = height_profile(x, r, {8, 8, 8}, 8.0, 0.25);
  ASSERT_EQ(quarter.size(), 32u);
  EXPECT_LT(quarter[1].porosity, quarter[0].porosity);
  EXPECT_NEAR(quarter[1].porosity, quarter[2].porosity, 1e-9);
  EXPECT_NEAR(quarter[0].porosity, quarter[3].porosity, 1e-9);
}

TEST(RelativeDensityError, MatchesTheSpreadOfSampledPorosities) {
  // Dr of independent normal porosities: the first-order error agrees with the sampled spread.
  const PorosityEstimate n_max{0.400, 0.002}, n_min{0.350, 0.0015}, n{0.360, 0.002};
  const DrEstimate d = relative_density(n_max, n_min, n);
  Rng rng(7);
  const auto normal = [&] {
    return std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * M_PI * rng.uniform());
  };
  double s = 0, s2 = 0;
  const int draws = 200000;
  for (int k = 0; k < draws; ++k) {
    const PorosityLimits l{n_max.value + n_max.standard_error * normal(),
                           n_min.value + n_min.standard_error * normal()};
    const double dr = relative_density(l, n.value + n.standard_error * normal());
    s += dr;
    s2 += dr * dr;
  }
  const double spread = std::sqrt((s2 - s * s / draws) / (draws - 1));
  EXPECT_NEAR(d.value, relative_density(PorosityLimits{0.4, 0.35}, 0.36), 1e-15);
  EXPECT_NEAR(d.standard_error / spread, 1.0, 0.05);
}

TEST(RelativeDensityError, SharedFluctuationsCancel) {
  // n_max and n measured on the same grains, fully correlated: a common shift s of both moves Dr
  // by (dDr/dn_max + dDr/dn) s, partly cancelling, instead of adding the two in quadrature.
  const PorosityEstimate n_max{0.400, 0.002}, n_min{0.350, 0.0}, n{0.370, 0.002};
  const DrEstimate independent = relative_density(n_max, n_min, n);
  const DrEstimate shared = relative_density(n_max, n_min, n, {0.0, 0.002 * 0.002, 0.0});
  const double g_max = 0.65 * 0.02 / (0.63 * 0.05 * 0.05), g_n = -0.65 * 0.6 / (0.05 * 0.63 * 0.63);
  EXPECT_NEAR(independent.standard_error, 0.002 * std::hypot(g_max, g_n), 1e-12);
  EXPECT_NEAR(shared.standard_error, 0.002 * std::fabs(g_max + g_n), 1e-12);
  EXPECT_LT(shared.standard_error, 0.6 * independent.standard_error);
  // The densest state measured against itself is Dr = 1 by definition, with no error at all.
  const DrEstimate dense = relative_density(n_max, {0.35, 0.002}, {0.35, 0.002}, {0.0, 0.0, 0.002 * 0.002});
  EXPECT_NEAR(dense.value, 1.0, 1e-12);
  EXPECT_NEAR(dense.standard_error, 0.0, 1e-8);  // the square root of a variance that cancels to rounding
}

}  // namespace
}  // namespace drpack
