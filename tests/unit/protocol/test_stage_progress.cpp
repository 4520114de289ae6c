#include <gtest/gtest.h>

#include <vector>

#include "drpack/protocol/stage.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

class NeverConverges final : public StopCriterion {
 public:
  bool check(const System&) override { return false; }
  std::vector<double> state() const override { return {}; }
  void restore(std::span<const double>) override {}
  std::string describe() const override { return "never"; }
};

// The progress line's ETA to the expected stop is the simulated time left to it at the rate the
// stage has run so far, as the bound to max_time is; past the expected stop only the bound is left.
TEST(StageProgress, EtaToTheExpectedStopScalesWithTheTimeLeftToIt) {
  System s = test::table1_box(0.02, 0.02, 0.05, 0.5);
  s.particles.add({0.01, 0.01, 0.025}, 0.002, test::density, {});  // falls freely for the whole stage
  s.set_time_step(1e-6);
  NeverConverges never;
  StageLimits limits{0.02, 1e-3, 1e-3};
  limits.expected_low = 0.005;
  limits.expected_high = 0.01;
  StageHooks hooks;
  std::vector<StageProgress> seen;
  hooks.progress = [&](const StageProgress& p) { seen.push_back(p); };
  hooks.progress_every_wall_seconds = 0.0;  // every 256 steps
  StageState state;
  run_stage(
      "fall", s, never, [](const System& sys) { return std::vector<double>{sys.time()}; }, limits, hooks,
      state);
  ASSERT_GT(seen.size(), 50u);
  bool before = false, after = false;
  for (const StageProgress& p : seen) {
    EXPECT_EQ(p.expected_low, 0.005);
    EXPECT_EQ(p.expected_high, 0.01);
    if (p.time < 0.005) {
      before = true;
      EXPECT_NEAR(p.eta_low_seconds / p.eta_seconds, (0.005 - p.time) / (0.02 - p.time), 1e-9);
      EXPECT_NEAR(p.eta_high_seconds / p.eta_seconds, (0.01 - p.time) / (0.02 - p.time), 1e-9);
    } else if (p.time > 0.01) {
      after = true;
      EXPECT_EQ(p.eta_low_seconds, 0.0);
      EXPECT_EQ(p.eta_high_seconds, 0.0);
      EXPECT_GT(p.eta_seconds, 0.0);
    }
  }
  EXPECT_TRUE(before && after);
}

}  // namespace
}  // namespace drpack
