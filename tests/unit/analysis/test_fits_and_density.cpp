#include <gtest/gtest.h>

#include <cmath>

#include "drpack/analysis/exponential_fit.hpp"
#include "drpack/analysis/relative_density.hpp"
#include "drpack/core/error.hpp"
#include "drpack/protocol/calibrate.hpp"

namespace drpack {
namespace {

TEST(ExponentialFit, RecoversThePapersCoefficientsFromSyntheticPoints) {
  const std::vector<double> mu{0.0, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8};
  std::vector<double> n;
  for (double m : mu) n.push_back(0.4016 - 0.0634 * std::exp(-6.008 * m));
  const ExponentialFit f = fit_exponential(mu, n);
  const PaperFit p = porosity_fit_in_paper_form(f);
  EXPECT_NEAR(p.a, 0.4016, 1e-6);
  EXPECT_NEAR(p.b, 0.0634, 1e-6);
  EXPECT_NEAR(p.c, 6.008, 1e-4);
  EXPECT_NEAR(f.r2, 1.0, 1e-9);
}

TEST(ExponentialFit, InverseRoundTrips) {
  const ExponentialFit f{0.4016, -0.0634, -6.008};
  for (double mu : {0.0, 0.044, 0.3}) EXPECT_NEAR(f.inverse(f(mu)), mu, 1e-12);
  EXPECT_NEAR(f.inverse(0.353), 0.044, 0.001);  // the paper's own example
  EXPECT_THROW(f.inverse(0.41), InputError);    // above the asymptote
}

TEST(ExponentialFit, NoisyDataStillFitsWell) {
  const std::vector<double> mu{0.0, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8};
  const std::vector<double> noise{0.0005, -0.0004, 0.0003, -0.0002, 0.0004, -0.0003, 0.0001};
  std::vector<double> cn;
  for (std::size_t k = 0; k < mu.size(); ++k)
    cn.push_back(5.392 + 1.471 * std::exp(-5.750 * mu[k]) + 10 * noise[k]);
  const PaperFit p = cn_fit_in_paper_form(fit_exponential(mu, cn));
  EXPECT_NEAR(p.a, 5.392, 0.02);
  EXPECT_NEAR(p.c, 5.75, 0.4);
  EXPECT_GT(p.r2, 0.99);
}

TEST(RelativeDensity, PapersExampleAndRoundTrip) {
  const PorosityLimits l{0.408, 0.338};
  EXPECT_NEAR(porosity_for_relative_density(l, 0.8), 0.353, 5e-4);
  for (double dr : {0.0, 0.25, 0.5, 0.8, 1.0})
    EXPECT_NEAR(relative_density(l, porosity_for_relative_density(l, dr)), dr, 1e-12);
  EXPECT_DOUBLE_EQ(porosity_for_relative_density(l, 0.0), 0.408);
  EXPECT_NEAR(porosity_for_relative_density(l, 1.0), 0.338, 1e-15);
}

TEST(RelativeDensity, RefusesDrOutsideTheUnitInterval) {
  const PorosityLimits l{0.408, 0.338};
  EXPECT_THROW(porosity_for_relative_density(l, 1.2), InputError);
  EXPECT_THROW(porosity_for_relative_density(l, -0.1), InputError);
  EXPECT_THROW(relative_density({0.3, 0.4}, 0.35), InputError);  // limits swapped
}

TEST(Calibration, TargetOutsideTheCalibrationIsRefused) {
  const std::vector<CompactionPoint> sweep{{0.0, 0.338, 6.8}, {0.1, 0.38, 6.0}, {0.8, 0.401, 5.4}};
  const CalibrationFits f = fit_sweep(sweep);
  EXPECT_THROW(friction_from_fit(f, sweep, 0.30), InputError);
  EXPECT_NO_THROW(friction_from_fit(f, sweep, 0.36));
}

TEST(Calibration, ClosedLoopInterpolatesBetweenBracketingPoints) {
  std::vector<CompactionPoint> pts;
  for (double mu : {0.0, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8})
    pts.push_back({mu, 0.4016 - 0.0634 * std::exp(-6.008 * mu), 6});
  const CalibrationFits f = fit_sweep(pts);
  // The measured curve sits 0.002 above the fit near the target: the loop corrects for it.
  pts.push_back({0.044, 0.4016 - 0.0634 * std::exp(-6.008 * 0.044) + 0.002, 6});
  const double next = next_friction(f, pts, 0.353);
  EXPECT_GT(next, 0.02);
  EXPECT_LT(next, 0.044);
}

TEST(Calibration, ClosedLoopUsesTheTightestBracketOfNoisyPoints) {
  // The full-box sweep and first two iterations (docs/RESULTS.md): n(mu) is not monotonic near
  // mu = 0.02 (0.3591 at 0.0200, 0.3542 at 0.0202), and the loop once proposed mu = 0 again.
  std::vector<CompactionPoint> pts{{0.0, 0.3469, 6.7}, {0.02, 0.3591, 6.6}, {0.05, 0.3654, 6.4},
                                   {0.1, 0.3660, 6.4}, {0.2, 0.3779, 5.9},  {0.4, 0.3861, 5.7},
                                   {0.8, 0.3873, 5.8}};
  const CalibrationFits f = fit_sweep(pts);
  pts.push_back({0.02022, 0.3542, 6.8});
  pts.push_back({0.02668, 0.3621, 6.5});
  const double next = next_friction(f, pts, 0.3552);
  EXPECT_GT(next, 0.02022 + 0.1 * (0.02668 - 0.02022) - 1e-12);
  EXPECT_LT(next, 0.02668 - 0.1 * (0.02668 - 0.02022) + 1e-12);
}

}  // namespace
}  // namespace drpack
