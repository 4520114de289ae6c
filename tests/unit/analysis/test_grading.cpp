#include <gtest/gtest.h>

#include "drpack/analysis/grading.hpp"
#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"

namespace drpack {
namespace {

Grading u153() {
  return Grading(read_grading_csv(DRPACK_SOURCE_DIR "/data/grading-U153.csv"),
                 GradingInterpolation::log_size);
}

TEST(Grading, ReferenceCurveStatistics) {
  const GradingStats s = u153().stats();
  EXPECT_NEAR(s.cu, 1.52, 0.01);
  EXPECT_NEAR(s.d10 / units::mm, 3.35, 0.01);
}

TEST(Grading, DrawnSampleReproducesTheMassCurve) {
  const Grading g = u153();
  Rng rng(42);
  std::vector<double> d;
  for (int i = 0; i < 10000; ++i) d.push_back(g.sample_diameter(rng));
  const SampleGrading s = compare_sample(g, d);
  EXPECT_LT(s.max_gap_percent, 2.0);
  EXPECT_NEAR(s.stats.cu, g.stats().cu, 0.03);
}

TEST(Grading, LinearInterpolationSamplesInverseCube) {
  // One linear segment: number density ~ 1/d^3, so the mean of 1/d^2 ... check the mass curve.
  const Grading g({{3e-3, 0}, {6.5e-3, 100}}, GradingInterpolation::linear);
  Rng rng(1);
  std::vector<double> d;
  for (int i = 0; i < 20000; ++i) d.push_back(g.sample_diameter(rng));
  EXPECT_LT(compare_sample(g, d).max_gap_percent, 1.5);
  EXPECT_NEAR(g.percent_passing(4.75e-3), 50.0, 1e-9);
}

TEST(Grading, RefusesBadCurvesNamingThePoint) {
  const auto expect_field = [](std::vector<GradingPoint> p, const std::string& field) {
    try {
      Grading g(std::move(p), GradingInterpolation::log_size);
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  expect_field({}, "grading");
  expect_field({{3e-3, 0}, {4e-3, 60}, {5e-3, 40}, {6e-3, 100}}, "grading[2]");  // decreasing
  expect_field({{3e-3, 0}, {2e-3, 100}}, "grading[1]");                          // sizes not increasing
  expect_field({{-3e-3, 0}, {2e-3, 100}}, "grading[0]");                         // negative size
  expect_field({{3e-3, 10}, {6e-3, 100}}, "grading[0]");                         // does not start at 0 %
}

}  // namespace
}  // namespace drpack
