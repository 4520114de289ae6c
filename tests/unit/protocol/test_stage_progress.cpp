#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "drpack/protocol/stage.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

class NeverConverges final : public StopCriterion {
 public:
  bool check(const SpecimenState&, const Engine&) override { return false; }
  std::vector<double> state() const override { return {}; }
  void restore(std::span<const double>) override {}
  std::string describe() const override { return "never"; }
};

// The progress line's ETA to the expected stop is the simulated time left to it at the rate the
// stage has run so far, as the bound to max_time is; past the expected stop only the bound is left.
TEST(StageProgress, EtaToTheExpectedStopScalesWithTheTimeLeftToIt) {
  SpecimenState s = test::table1_box(0.02, 0.02, 0.05, 0.5);
  s.particles.add({0.01, 0.01, 0.025}, 0.002, test::density, {});  // falls freely for the whole stage
  set_time_step(s, 1e-6, DashpotTiming::centred);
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
      "fall", s, never, [](const SpecimenState& sys) { return std::vector<double>{sys.time}; }, limits, hooks,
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

// docs/architecture.md's recipe "Add an engine", followed once: an engine of the test's own that
// advances the specimen with drpack's own engine in blocks of 7 steps and counts them. A stage
// hands every step to it, in blocks no longer than it asks, and lets it finish once; it never
// asks for the particles (advance), and measures them (measure) after the blocks that end on a
// sample or a check, and after no other (no progress hook here).
class CountingEngine final : public Engine {
 public:
  void advance(SpecimenState& specimen, std::uint64_t steps) override {
    advance_walls_only(specimen, steps);
    ++fetched;
  }
  void advance_walls_only(SpecimenState& specimen, std::uint64_t steps) override {
    EXPECT_LE(steps, max_steps_per_advance(specimen));
    own.advance(specimen, steps);
    advanced += steps;
  }
  StateMeasures measure(const SpecimenState& specimen, const PackingSumsRequest& request) const override {
    if (measured_at.empty() || measured_at.back() != specimen.steps) measured_at.push_back(specimen.steps);
    return Engine::measure(specimen, request);
  }
  std::uint64_t max_steps_per_advance(const SpecimenState&) const override { return 7; }
  std::string name() const override { return "counting"; }
  void store_history(SpecimenState& specimen) const override { own.store_history(specimen); }
  void finish(SpecimenState&) override { ++finished; }
  OwnEngine own;
  std::uint64_t advanced = 0;
  int fetched = 0, finished = 0;
  mutable std::vector<std::uint64_t> measured_at;  // the steps after which the particles were measured
};

TEST(StageEngine, EveryStepOfAStageGoesThroughItsEngine) {
  SpecimenState s = test::table1_box(0.02, 0.02, 0.05, 0.5);
  s.particles.add({0.01, 0.01, 0.025}, 0.002, test::density, {});
  set_time_step(s, 1e-6, DashpotTiming::centred);
  NeverConverges never;
  StageHooks hooks;
  const auto engine = std::make_shared<CountingEngine>();
  hooks.engine = engine;
  StageState state;
  const StageOutcome out = run_stage(
      "fall", s, never,
      [&](const SpecimenState& sys) { return std::vector<double>{engine->measure(sys, {}).kinetic_energy}; },
      StageLimits{0.001, 1e-4, 1e-4}, hooks, state);
  EXPECT_EQ(engine->advanced, out.steps);
  EXPECT_EQ(s.steps, out.steps);
  EXPECT_GT(out.steps, 900u);
  EXPECT_EQ(engine->finished, 1);
  EXPECT_EQ(engine->fetched, 0);
  // Samples every 1e-4 s, 100 steps: the particles are measured after those blocks only (and at
  // the stage's start).
  std::vector<std::uint64_t> expected{0};
  for (std::uint64_t k = 100; k <= out.steps; k += 100) expected.push_back(k);
  EXPECT_EQ(engine->measured_at, expected);
}

}  // namespace
}  // namespace drpack
