#include <gtest/gtest.h>

#include "drpack/analysis/measurement_sphere.hpp"
#include "drpack/core/rng.hpp"

// A namespace of its own: its Lattice stays out of the other tests' way in a unity build.
namespace drpack::test_measurement_sphere {
namespace {

TEST(LensVolume, MatchesMonteCarloIntegration) {
  const double R = 1.0, r = 0.6, d = 1.2;
  Rng rng(5);
  long inside = 0;
  const long n = 4000000;
  for (long k = 0; k < n; ++k) {
    const Vec3 p{rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r)};
    if (norm2(p) <= r * r && norm2(p + Vec3{d, 0, 0}) <= R * R) ++inside;
  }
  const double mc = 8.0 * r * r * r * inside / n;
  EXPECT_NEAR(lens_volume(R, r, d), mc, 3e-3 * mc);
}

TEST(LensVolume, LimitsAreWholeAndEmpty) {
  EXPECT_DOUBLE_EQ(lens_volume(2.0, 0.5, 1.0), 4.0 / 3.0 * M_PI * 0.125);
  EXPECT_DOUBLE_EQ(lens_volume(2.0, 0.5, 2.5), 0.0);
  EXPECT_NEAR(lens_volume(2.0, 0.5, 1.5 + 1e-12), 4.0 / 3.0 * M_PI * 0.125, 1e-9);
  EXPECT_NEAR(lens_volume(2.0, 0.5, 2.5 - 1e-9), 0.0, 1e-12);
}

// Touching spheres of radius 0.5 on a lattice with the given basis, cubic cell of side a.
struct Lattice {
  std::vector<Vec3> x;
  std::vector<double> r;
};
Lattice lattice(const std::vector<Vec3>& basis, double a, double radius, int cells) {
  Lattice l;
  for (int i = -cells; i <= cells; ++i)
    for (int j = -cells; j <= cells; ++j)
      for (int k = -cells; k <= cells; ++k)
        for (const Vec3& b : basis) {
          l.x.push_back(Vec3{double(i), double(j), double(k)} * a + b * a);
          l.r.push_back(radius);
        }
  return l;
}

void expect_porosity_converges(const std::vector<Vec3>& basis, double a, double exact) {
  const Lattice l = lattice(basis, a, 0.5, 14);
  // Off-lattice centre: the error shrinks with the sphere, not by symmetry luck.
  const auto error = [&](double R) {
    return std::fabs(measure(l.x, l.r, {}, {{0.137, 0.291, 0.053}, R}).porosity - exact);
  };
  const double small = error(1.5), large = error(12.0);
  EXPECT_LT(large, small);
  EXPECT_LT(large, 1e-3);
}

TEST(MeasurementSphere, SimpleCubicPorosity) {
  expect_porosity_converges({{0, 0, 0}}, 1.0, 1.0 - M_PI / 6.0);  // 0.4764
}
TEST(MeasurementSphere, BodyCentredCubicPorosity) {
  expect_porosity_converges({{0, 0, 0}, {0.5, 0.5, 0.5}}, 2.0 / std::sqrt(3.0),
                            1.0 - M_PI * std::sqrt(3.0) / 8.0);  // 0.3198
}
TEST(MeasurementSphere, FaceCentredCubicPorosity) {
  expect_porosity_converges({{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}, std::sqrt(2.0),
                            1.0 - M_PI / (3.0 * std::sqrt(2.0)));  // 0.2595
}

TEST(MeasurementSphere, MeanCoordinationOfCentresInside) {
  const std::vector<Vec3> x{{0, 0, 0}, {0.5, 0, 0}, {5, 0, 0}};
  const std::vector<double> r{0.1, 0.1, 0.1};
  const std::vector<int> cn{2, 4, 100};
  const SphereMeasurement m = measure(x, r, cn, {{0, 0, 0}, 1.0});
  EXPECT_EQ(m.particles, 2u);
  EXPECT_DOUBLE_EQ(m.coordination_number, 3.0);
}

}  // namespace
}  // namespace drpack::test_measurement_sphere
