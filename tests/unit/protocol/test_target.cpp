#include <gtest/gtest.h>

#include <cmath>

#include "drpack/core/error.hpp"
#include "drpack/core/rng.hpp"
#include "drpack/protocol/target.hpp"

namespace drpack {
namespace {

// A synthetic material: n(mu) on the paper's curve, each compaction off it by normal noise of
// `sigma`, and Dr with the first-order error of independent measurements.
struct NoisyMaterial {
  double sigma;
  Rng rng{17};
  int compactions = 0;
  static double curve(double mu) { return 0.4016 - 0.0634 * std::exp(-6.008 * mu); }
  double normal() { return std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * M_PI * rng.uniform()); }
  PorosityEstimate measure(double mu) { return {curve(mu) + sigma * normal(), sigma}; }
};

struct Calibrated {
  PorosityEstimate n_max, n_min;
  std::vector<CompactionPoint> sweep;
  CalibrationFits fits;
};

Calibrated calibrate(NoisyMaterial& m) {
  Calibrated c;
  for (double mu : {0.0, 0.05, 0.1, 0.2, 0.4, 0.8}) {
    const PorosityEstimate n = m.measure(mu);
    c.sweep.push_back({mu, n.value, 6.0, n.standard_error});
  }
  c.n_min = {c.sweep.front().porosity, m.sigma};
  c.n_max = {0.4016 + m.sigma * m.normal(), m.sigma};
  c.fits = fit_sweep(c.sweep);
  return c;
}

TargetOutcome run(NoisyMaterial& m, const Calibrated& c, TargetRequest request) {
  const CompactAt compact = [&](double mu) {
    ++m.compactions;
    const PorosityEstimate n = m.measure(mu);
    return MeasuredCompaction{mu, n, 6.0, relative_density(c.n_max, c.n_min, n)};
  };
  return find_friction_for_dr(request, {c.n_max.value, c.n_min.value}, c.fits, c.sweep, compact);
}

TEST(TargetLoop, ReachesATargetThatTheNoiseResolves) {
  // sigma 0.0005 in n is about 0.01 in Dr here: a tolerance of 0.02 is reached in a few steps.
  int reached = 0, compactions = 0;
  for (int trial = 0; trial < 40; ++trial) {
    NoisyMaterial m{0.0005};
    m.rng = Rng(100 + trial);
    const Calibrated c = calibrate(m);
    const TargetOutcome o = run(m, c, {0.8, 0.02, 5});
    reached += o.reached;
    compactions += m.compactions;
    const auto& best = o.iterations[o.best];
    for (const auto& it : o.iterations)
      EXPECT_GE(std::fabs(it.dr.value - 0.8), std::fabs(best.dr.value - 0.8));
    if (o.reached) {
      EXPECT_LE(std::fabs(best.dr.value - 0.8), 0.02);
    }
  }
  EXPECT_GE(reached, 38);
  EXPECT_LE(compactions, 40 * 2.5);  // the fit's first guess usually lands
}

TEST(TargetLoop, StopsAtTheIterationLimitAndSaysWhy) {
  NoisyMaterial m{0.0005};
  const Calibrated c = calibrate(m);
  const TargetOutcome o = run(m, c, {0.8, 1e-9, 3});
  EXPECT_FALSE(o.reached);
  EXPECT_LE(o.iterations.size(), 3u);
  EXPECT_FALSE(o.stop_reason.empty());
}

TEST(TargetLoop, RefusesADrOutsideTheCalibration) {
  NoisyMaterial m{0.0};
  Calibrated c = calibrate(m);
  c.n_max = {0.45, 0.0};  // the loose state is looser than anything the sweep measured
  try {
    run(m, c, {0.05, 0.02, 5});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "target.dr");
  }
}

TEST(TargetLoop, ResolutionIsTheMedianDrError) {
  std::vector<MeasuredCompaction> s(3);
  s[0].dr.standard_error = 0.03;
  s[1].dr.standard_error = 0.01;
  s[2].dr.standard_error = 0.02;
  EXPECT_DOUBLE_EQ(dr_resolution(s), 0.02);
}

}  // namespace
}  // namespace drpack
