#pragma once
// The stop criterion of every stage: stop when the state is resolved, not later.
// - Porosity: the core porosity (the measure Dr is taken from) has a trend, fitted over the last
//   `window`, that times the stage's elapsed time stays below `resolved_fraction` of the core's
//   own standard error. For a creep that slows as log(t), as a frictionless bed under a platen
//   does, trend x t is the change over the next e-fold of time: running the stage twice as long
//   again would move the porosity by less than that fraction of what the specimen can resolve.
// - Stress (under a platen): the mean platen stress over the window within stress_tolerance of
//   its target; the stress is averaged over every step, so a force that flips from step to step
//   does not fool the test.
// - Motion: translational kinetic energy per unit mass below max_specific_kinetic_energy.
// The evidence for the defaults (what the porosity does after the stop) is in docs/RESULTS.md.
#include <cmath>
#include <deque>
#include <optional>

#include "drpack/analysis/packing.hpp"
#include "drpack/protocol/stage.hpp"

namespace drpack {

struct SteadyStateSettings {
  double window = 0.02;                         // s
  double resolved_fraction = 0.25;              // of the core porosity's standard error
  double stress_tolerance = 0.02;               // relative
  double max_specific_kinetic_energy = 1.0e-5;  // J/kg (r.m.s. speed 4.5 mm/s); infinity to ignore
};

class SteadyStateCriterion final : public StopCriterion {
 public:
  // `target_stress`: the platen's, or none for a bed with a free surface. The particles' mass is
  // taken once: it does not change during a stage, and its order-free sum sorts every mass.
  SteadyStateCriterion(const SteadyStateSettings& s, const Container& box,
                       std::optional<double> target_stress, const ParticleStore& particles,
                       const AnalysisSettings& analysis);
  void on_step(const SpecimenState& specimen) override;
  bool check(const SpecimenState& specimen, const Engine& engine) override;
  std::vector<double> state() const override;
  void restore(std::span<const double> st) override;
  std::string describe() const override;
  // The platen stress averaged over every step of the last check interval (on the vibration
  // table one whole cycle), Pa; NaN before the first check.
  double last_interval_stress() const { return history_.empty() ? NAN : history_.back().stress; }

 private:
  struct Point {
    double time, porosity, standard_error, stress;
  };
  bool resolved() const;
  SteadyStateSettings s_;
  Container box_;
  std::optional<double> target_stress_;
  double total_mass_;
  GrainSizes sizes_;
  AnalysisSettings analysis_;
  double sum_stress_ = 0;
  long count_ = 0;
  std::deque<Point> history_;
};

// The particles' measures for a sample or a check, where `engine` has them: with the stated
// sphere's reading when `sphere`, and the core's porosity under the platen or, in a bed without
// one, under its free surface's level (the bed's height, measured first, less d_max).
StateMeasures measure_stage(const Engine& engine, const SpecimenState& specimen,
                            const AnalysisSettings& analysis, const Container& box, GrainSizes sizes,
                            bool sphere);

// Bulk porosity below the platen and above the floor of a box specimen.
double porosity_below_platen(const SpecimenState& specimen, const Container& box, double solid_volume);

// The platen's height, or none when the box has no platen.
std::optional<double> platen_height(const SpecimenState& specimen);

}  // namespace drpack
