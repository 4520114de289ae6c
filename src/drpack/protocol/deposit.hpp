#pragma once
// Paper 3.1 step (2): the spheres fall under gravity with an initial downward speed (0.8 m/s,
// the speed of soil poured from 2-5 cm) and settle; the state at rest is the loosest, n_max.
#include "drpack/analysis/packing.hpp"
#include "drpack/protocol/stage.hpp"

namespace drpack {

// At rest: the kinetic energy below a fraction of its peak in this stage and the mean
// unbalanced force below a fraction of the mean weight, both held for hold_time.
struct RestCriterionSettings {
  double kinetic_energy_fraction = 1.0e-6;
  double max_unbalanced_force_ratio = 1.0e-2;
  double hold_time = 0.02;  // s
};

class RestCriterion final : public StopCriterion {
 public:
  explicit RestCriterion(const RestCriterionSettings& s) : s_(s) {}
  bool check(const System& system) override;
  std::vector<double> state() const override { return {peak_, held_since_}; }
  void restore(std::span<const double> st) override {
    peak_ = st[0];
    held_since_ = st[1];
  }
  std::string describe() const override;

 private:
  RestCriterionSettings s_;
  double peak_ = 0.0;
  double held_since_ = -1.0;
};

struct DepositionSettings {
  double initial_speed = 0.8;  // m/s, downward
  StageLimits limits{3.0, 1.0e-3, 5.0e-3};
  RestCriterionSettings rest;
};

// Fresh start: every sphere gets the initial velocity; the stage clock starts at zero.
void prepare_deposition(System& system, const DepositionSettings& settings);

// Columns: time, kinetic_energy, porosity, cn, bed_height, unbalanced_force_ratio.
StageOutcome run_deposition(System& system, const DepositionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state);

}  // namespace drpack
