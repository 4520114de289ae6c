// docs/architecture.md's recipe "Add a protocol stage", followed once outside the library: a stop
// criterion, a run function over run_stage, and a StageSpec the pipeline runs, caches and reuses.
// The stage here lets a generated bed fall for a few milliseconds; what is tested is the seam.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "drpack/io/case_config.hpp"
#include "drpack/pipeline/pipeline.hpp"
#include "drpack/protocol/generate.hpp"
#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/stage.hpp"
#include "support/scratch.hpp"

namespace drpack::new_stage {
namespace {

namespace fs = std::filesystem;

// Step 1: the stop criterion: converged once the stage's clock reaches `until`.
class AfterTime final : public StopCriterion {
 public:
  explicit AfterTime(double until) : until_(until) {}
  bool check(const SpecimenState& s, const Engine&) override { return s.time >= until_; }
  std::vector<double> state() const override { return {}; }
  void restore(std::span<const double>) override {}
  std::string describe() const override { return "after " + std::to_string(until_) + " s"; }

 private:
  double until_;
};

// Step 2: the run function: run_stage with the criterion and a sampler of its own columns.
StageOutcome run_fall(SpecimenState& s, const StageHooks& hooks, StageState& state) {
  AfterTime criterion(2.0e-3);
  if (state.series.columns.empty()) state.series.columns = {"time", "kinetic_energy"};
  StageLimits limits;
  limits.max_time = 0.05;
  limits.check_interval = 5.0e-4;
  limits.sample_interval = 5.0e-4;
  return run_stage(
      "fall", s, criterion,
      [](const SpecimenState& x) {
        return std::vector<double>{x.time, kinetic_energy(x)};
      },
      limits, hooks, state);
}

const char* const case_text =
    "[grading]\npoints = [[3.0, 0.0], [4.0, 100.0]]\n"
    "[container]\nx_mm = 30\ny_mm = 30\nz_mm = 60\n";

// Step 3: the stage's spec, its inputs hashed for the cache; `prepared` counts fresh starts.
StageSpec fall_spec(const CaseConfig& c, int& prepared, double seed) {
  return {"fall",
          "fall",
          {c.resolved["grading"], c.resolved["container"], seed},
          [&c, &prepared, seed] {
            ++prepared;
            PlacementSettings ps = c.placement;
            ps.seed = static_cast<std::uint64_t>(seed);
            return make_container_specimen(place_spheres(c.grading(), c.box, c.material.density, ps), c.box,
                                           c.material, c.engine);
          },
          run_fall,
          1,
          std::nullopt};
}

TEST(NewStage, RunsThroughThePipelineAndIsKeptAndReused) {
  const std::string out = test::scratch_path("new-stage", "run");
  fs::remove_all(out);
  const CaseConfig c = parse_case(case_text, "fall.toml", DRPACK_SOURCE_DIR);
  int prepared = 0;
  std::vector<Vec3> first_positions;
  {
    Pipeline p(c, case_text, out);
    const StageResult r = p.stage(fall_spec(c, prepared, 1));
    EXPECT_EQ(prepared, 1);
    EXPECT_TRUE(r.record.converged);
    EXPECT_GE(r.record.simulated_time, 2.0e-3);  // at the first check after it
    EXPECT_LE(r.record.simulated_time, 2.5e-3 + 1.0e-5);
    EXPECT_GT(r.record.particles, 50u);
    EXPECT_TRUE(fs::exists(out + "/fall/state.drpk"));
    EXPECT_TRUE(fs::exists(out + "/fall/result.json"));
    std::ifstream series(out + "/fall/series.csv");
    std::string header;
    std::getline(series, header);
    EXPECT_EQ(header, "time,kinetic_energy");
    // Asked again in the same run: from memory, not prepared again; its state from its file.
    EXPECT_EQ(p.stage(fall_spec(c, prepared, 1)).record.simulated_time, r.record.simulated_time);
    EXPECT_EQ(prepared, 1);
    first_positions = r.state().specimen.particles.position;
    EXPECT_EQ(first_positions.size(), r.record.particles);
  }
  {
    Pipeline p(c, case_text, out);  // a later run: from disk, not run again
    const StageResult again = p.stage(fall_spec(c, prepared, 1));
    EXPECT_EQ(prepared, 1);
    EXPECT_EQ(again.state().specimen.particles.position, first_positions);
    // Other inputs: run again, over the same folder.
    p.stage(fall_spec(c, prepared, 2));
    EXPECT_EQ(prepared, 2);
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace drpack::new_stage
