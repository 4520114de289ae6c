#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "drpack/analysis/exponential_fit.hpp"
#include "drpack/core/error.hpp"

namespace drpack {
namespace {

// The paper's porosity curve n = 0.4016 - 0.0634 exp(-6.008 mu), as y = a + b exp(c x).
constexpr double kA = 0.4016, kB = -0.0634, kC = -6.008;
const std::vector<double> kMu{0.0, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8};

double paper(double mu) { return kA + kB * std::exp(kC * mu); }

std::vector<double> paper_points(std::span<const double> noise = {}) {
  std::vector<double> n;
  for (std::size_t k = 0; k < kMu.size(); ++k) n.push_back(paper(kMu[k]) + (noise.empty() ? 0.0 : noise[k]));
  return n;
}

// Fixed noise of a few 0.001, the scale of the porosities the sweeps measure.
const std::vector<double> kNoise{0.0011, -0.0017, 0.0006, 0.0019, -0.0008, -0.0013, 0.0004};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double std_dev(const std::vector<double>& v) {
  double mean = 0.0;
  for (double e : v) mean += e / v.size();
  double ss = 0.0;
  for (double e : v) ss += (e - mean) * (e - mean);
  return std::sqrt(ss / (v.size() - 1));
}

TEST(ExponentialFitErrors, WeightedFitOfExactDataRecoversTheCoefficients) {
  const std::vector<double> n = paper_points();
  // Unequal sigmas, so the weights really differ from point to point.
  const std::vector<double> sigma{0.001, 0.004, 0.002, 0.003, 0.001, 0.002, 0.005};
  const ExponentialFit f = fit_exponential(kMu, n, sigma);
  EXPECT_NEAR(f.a, kA, 1e-6);
  EXPECT_NEAR(f.b, kB, 1e-6);
  EXPECT_NEAR(f.c, kC, 1e-4);
  EXPECT_NEAR(f.r2, 1.0, 1e-9);
  EXPECT_LT(f.chi2, 1e-12);
  EXPECT_EQ(f.dof, 4);
  // chi2 ~ 0 < dof: the sigmas alone set the errors, which stay finite and positive.
  for (double s : {f.sa, f.sb, f.sc}) {
    EXPECT_TRUE(std::isfinite(s));
    EXPECT_GT(s, 0.0);
  }
}

TEST(ExponentialFitErrors, APointWithAHugeSigmaHasNoInfluence) {
  std::vector<double> mu = kMu, n = paper_points(kNoise);
  std::vector<double> sigma(mu.size(), 0.002);
  const ExponentialFit without = fit_exponential(mu, n, sigma);
  // An outlier 0.05 off the curve: at sigma = 0.002 it drags the fit, at sigma = 1e3 it must not.
  mu.push_back(0.3);
  n.push_back(paper(0.3) + 0.05);
  sigma.push_back(1e3);
  const ExponentialFit ignored = fit_exponential(mu, n, sigma);
  EXPECT_NEAR(ignored.a, without.a, 1e-6);
  EXPECT_NEAR(ignored.b, without.b, 1e-6);
  EXPECT_NEAR(ignored.c, without.c, 1e-6);
  sigma.back() = 0.002;
  const ExponentialFit dragged = fit_exponential(mu, n, sigma);
  EXPECT_GT(std::abs(dragged.a - without.a), 1e-3);  // so the check above can fail
}

TEST(ExponentialFitErrors, ReportedErrorsMatchTheScatterOfRepeatedFits) {
  constexpr int kSets = 500;
  constexpr double kSigma = 0.002, kY = 0.37;
  const double x_true = std::log((kY - kA) / kB) / kC;
  const std::vector<double> sigma(kMu.size(), kSigma);
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> noise(0.0, kSigma);
  std::vector<double> a, b, c, x, sa, sb, sc, sx;
  int cover_a = 0, cover_b = 0, cover_c = 0, cover_x = 0;
  std::vector<double> n(kMu.size());
  for (int set = 0; set < kSets; ++set) {
    for (std::size_t k = 0; k < kMu.size(); ++k) n[k] = paper(kMu[k]) + noise(rng);
    const ExponentialFit f = fit_exponential(kMu, n, sigma);
    ASSERT_TRUE(f.converged);
    a.push_back(f.a);
    b.push_back(f.b);
    c.push_back(f.c);
    x.push_back(f.inverse(kY));
    sa.push_back(f.sa);
    sb.push_back(f.sb);
    sc.push_back(f.sc);
    sx.push_back(f.inverse_standard_error(kY));
    cover_a += std::abs(f.a - kA) < 1.96 * f.sa;
    cover_b += std::abs(f.b - kB) < 1.96 * f.sb;
    cover_c += std::abs(f.c - kC) < 1.96 * f.sc;
    cover_x += std::abs(x.back() - x_true) < 1.96 * sx.back();
  }
  const struct {
    const char* name;
    double ratio, coverage;
  } checks[] = {{"a", std_dev(a) / median(sa), cover_a / double(kSets)},
                {"b", std_dev(b) / median(sb), cover_b / double(kSets)},
                {"c", std_dev(c) / median(sc), cover_c / double(kSets)},
                {"x at y = 0.37", std_dev(x) / median(sx), cover_x / double(kSets)}};
  for (const auto& k : checks) {
    SCOPED_TRACE(k.name);
    RecordProperty(std::string("sd_over_median_se_") + k.name[0], std::to_string(k.ratio));
    RecordProperty(std::string("coverage_") + k.name[0], std::to_string(k.coverage));
    EXPECT_NEAR(k.ratio, 1.0, 0.2);
    // Above 0.95 on average: the max(1, chi2/dof) scale only ever widens the intervals.
    EXPECT_GE(k.coverage, 0.90);
    EXPECT_LE(k.coverage, 0.99);  // 500 sets: the binomial spread of the coverage is 0.01
  }
}

TEST(ExponentialFitErrors, BadSigmaIsRefusedNamingFit) {
  const std::vector<double> n = paper_points();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> bad{
      std::vector<double>(kMu.size() - 1, 0.002),      std::vector<double>(kMu.size() + 1, 0.002),
      {0.002, 0.002, 0.0, 0.002, 0.002, 0.002, 0.002}, {0.002, -0.002, 0.002, 0.002, 0.002, 0.002, 0.002},
      {0.002, 0.002, 0.002, nan, 0.002, 0.002, 0.002}, {0.002, 0.002, 0.002, 0.002, 0.002, 0.002, inf}};
  for (const std::vector<double>& sigma : bad) {
    try {
      fit_exponential(kMu, n, sigma);
      ADD_FAILURE() << "sigma of " << sigma.size() << " values accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "fit");
    }
  }
}

TEST(ExponentialFitErrors, UnweightedResultsAreUnchanged) {
  // Recorded from the fit before weights existed (g++ 12, -O2 and the CMake Release flags alike).
  const std::vector<double> n = paper_points(kNoise);
  const ExponentialFit f = fit_exponential(kMu, n);
  const ExponentialFit g = fit_exponential(kMu, n, false);
  const double want[] = {0.40118317871803028, -0.062677532306198838, -6.0483220090996817,
                         0.99717802441128689, 0.0012018263240237545, 0.0,
                         0.35334872178802135, 0.19047402193620672,   0.75275651151761291,
                         0.011249352283386572};
  const double got[] = {f.a, f.b, f.c, f.r2, f.rms, g.a, g.b, g.c, g.r2, g.rms};
  for (int i = 0; i < 10; ++i) {
#ifdef __AVX__
    // -march=native (DRPACK_NATIVE): Eigen's wider packets sum in another order, last bits move.
    EXPECT_NEAR(got[i], want[i], 1e-13 * std::abs(want[i])) << i;
#else
    EXPECT_EQ(got[i], want[i]) << i;
#endif
  }
  // And through the weighted overload with an empty sigma: the same path.
  const ExponentialFit e = fit_exponential(kMu, n, std::span<const double>{});
  EXPECT_EQ(e.a, f.a);
  EXPECT_EQ(e.b, f.b);
  EXPECT_EQ(e.c, f.c);
  EXPECT_EQ(e.chi2, f.chi2);
}

TEST(ExponentialFitErrors, ErrorsScaleByTheScatterOnlyWhenItExceedsTheSigmas) {
  const std::vector<double> n = paper_points(kNoise);
  const ExponentialFit plain = fit_exponential(kMu, n);
  EXPECT_NEAR(plain.chi2, plain.rms * plain.rms * kMu.size(), 1e-15);
  // sigma = 1 divides exactly: the same curve, bit for bit; chi2/dof ~ 1e-6 < 1, so the errors
  // are the unscaled (J^T J)^{-1}, i.e. the unweighted ones divided by chi2/dof.
  const ExponentialFit unit = fit_exponential(kMu, n, std::vector<double>(kMu.size(), 1.0));
  EXPECT_EQ(unit.a, plain.a);
  EXPECT_EQ(unit.b, plain.b);
  EXPECT_EQ(unit.c, plain.c);
  const double s2 = plain.chi2 / plain.dof;
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(unit.covariance[i] * s2, plain.covariance[i], 1e-9 * std::abs(plain.covariance[i]));
  // sigma far below the scatter (chi2/dof >> 1): the scatter wins, as in the unweighted fit.
  const ExponentialFit tiny = fit_exponential(kMu, n, std::vector<double>(kMu.size(), 1e-5));
  EXPECT_NEAR(tiny.sa, plain.sa, 1e-6 * plain.sa);
  EXPECT_NEAR(tiny.sb, plain.sb, 1e-6 * plain.sb);
  EXPECT_NEAR(tiny.sc, plain.sc, 1e-6 * plain.sc);
  // The covariance is symmetric and its diagonal gives sa, sb, sc.
  EXPECT_DOUBLE_EQ(plain.covariance[1], plain.covariance[3]);
  EXPECT_DOUBLE_EQ(plain.covariance[5], plain.covariance[7]);
  EXPECT_DOUBLE_EQ(plain.sa * plain.sa, plain.covariance[0]);
  EXPECT_DOUBLE_EQ(plain.sc * plain.sc, plain.covariance[8]);
}

TEST(ExponentialFitErrors, NoDegreesOfFreedom) {
  const std::vector<double> mu{0.0, 0.1, 0.4}, n{paper(0.0), paper(0.1), paper(0.4)};
  const ExponentialFit plain = fit_exponential(mu, n);
  EXPECT_EQ(plain.dof, 0);
  EXPECT_TRUE(std::isnan(plain.sa) && std::isnan(plain.sb) && std::isnan(plain.sc));
  EXPECT_TRUE(std::isnan(plain.inverse_standard_error(0.37)));
  const ExponentialFit weighted = fit_exponential(mu, n, std::vector<double>(3, 0.002));
  EXPECT_TRUE(std::isfinite(weighted.sa) && weighted.sa > 0.0);
  EXPECT_TRUE(std::isfinite(weighted.sc) && weighted.sc > 0.0);
}

TEST(ExponentialFitErrors, WithoutOffsetAHasZeroVariance) {
  const std::vector<double> x{0.0, 0.5, 1.0, 1.5, 2.0};
  const std::vector<double> y{2.01, 1.21, 0.74, 0.44, 0.27};
  const ExponentialFit f = fit_exponential(x, y, false);
  EXPECT_EQ(f.dof, 3);
  EXPECT_EQ(f.sa, 0.0);
  for (int i : {0, 1, 2, 3, 6}) EXPECT_EQ(f.covariance[i], 0.0) << i;
  EXPECT_GT(f.sb, 0.0);
  EXPECT_GT(f.sc, 0.0);
  // At x = 0 the curve is b, so its error is sb.
  EXPECT_NEAR(f.standard_error(0.0), f.sb, 1e-15);
}

TEST(ExponentialFitErrors, InverseErrorIsTheCurveErrorOverItsSlope) {
  // Delta method: y = f(x; p) fixed gives dx/dp = -(df/dp) / f'(x), so se(x) = se(f(x)) / |f'(x)|.
  const ExponentialFit f = fit_exponential(kMu, paper_points(kNoise), std::vector<double>(kMu.size(), 0.002));
  for (double y : {0.345, 0.353, 0.37, 0.39}) {
    const double x = f.inverse(y);
    const double slope = f.b * f.c * std::exp(f.c * x);
    const double se = f.inverse_standard_error(y);
    EXPECT_NEAR(se, f.standard_error(x) / std::abs(slope), 1e-10 * se);
  }
  EXPECT_THROW(f.inverse_standard_error(0.45), InputError);  // above the asymptote
  // A curve given by its coefficients alone is exact.
  const ExponentialFit exact{kA, kB, kC};
  EXPECT_EQ(exact.standard_error(0.1), 0.0);
  EXPECT_EQ(exact.inverse_standard_error(0.37), 0.0);
}

}  // namespace
}  // namespace drpack
