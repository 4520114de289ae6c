#include <gtest/gtest.h>

#include "drpack/analysis/coordination.hpp"

namespace drpack {
namespace {

TEST(Coordination, SimpleCubicInteriorHasSixWithinTolerance) {
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        x.push_back({i * 1.01, j * 1.01, k * 1.01});  // gaps of 0.01
        r.push_back(0.5);
      }
  const auto cn_loose = contact_counts(x, r, 0.005);
  const auto cn = contact_counts(x, r, 0.02);
  EXPECT_EQ(cn_loose[62], 0);  // centre: gap 0.01 > tolerance 0.005
  EXPECT_EQ(cn[62], 6);
  EXPECT_EQ(cn[0], 3);  // corner
}

TEST(Coordination, MechanicalCnLeavesOutRattlers) {
  // CN: 0, 1, 3, 3, 3 (Thornton: (2C - N1) / (N - N0 - N1) with 2C = sum of CN = 10).
  const std::vector<int> cn{0, 1, 3, 3, 3};
  const CoordinationStats s = coordination_stats(cn);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.mechanical, (10.0 - 1.0) / 3.0);
  ASSERT_EQ(s.histogram.size(), 4u);
  EXPECT_EQ(s.histogram[3], 3);
}

TEST(Coordination, CnVersusSizeRecoversAnExponential) {
  std::vector<double> r;
  std::vector<int> cn;
  for (int k = 0; k < 2000; ++k) {
    const double ratio = 1.0 + 1.2 * (k % 100) / 99.0;
    r.push_back(0.5 * ratio);
    cn.push_back(static_cast<int>(std::lround(3.0 * std::exp(0.5 * ratio))));
  }
  const CnSizeRelation rel = cn_versus_size(r, cn);
  EXPECT_EQ(rel.bins.size(), 10u);
  EXPECT_NEAR(rel.a, 3.0, 0.15);
  EXPECT_NEAR(rel.b, 0.5, 0.03);
  EXPECT_GT(rel.r2, 0.95);  // CN are integers: rounding costs some R2
}

TEST(Coordination, SparseBinsAreLeftOutOfTheFit) {
  std::vector<double> r(50, 1.0);
  std::vector<int> cn(50, 4);
  r.push_back(2.0);  // a lone large sphere in the top bin
  cn.push_back(40);
  const CnSizeRelation rel = cn_versus_size(r, cn);
  EXPECT_FALSE(rel.bins.back().used_in_fit);
  EXPECT_TRUE(rel.bins.front().used_in_fit);
}

}  // namespace
}  // namespace drpack
