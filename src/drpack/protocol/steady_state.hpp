#pragma once
// The stop criterion of compaction and vibration under the platen: over the last `window` of
// simulated time the bulk porosity below the platen changed by less than porosity_tolerance, the
// mean platen stress is within stress_tolerance of its target, and the kinetic energy per unit
// mass is below max_specific_kinetic_energy. Porosity and stress are averaged over every step of
// each check interval, so a vibrating floor or a platen force that flips from step to step does
// not fool the test.
#include <deque>

#include "drpack/analysis/porosity.hpp"
#include "drpack/protocol/stage.hpp"

namespace drpack {

struct SteadyStateSettings {
  double window = 0.05;  // s
  double porosity_tolerance = 1.0e-4;
  double stress_tolerance = 0.01;               // relative
  double max_specific_kinetic_energy = 1.0e-6;  // J/kg; infinity to ignore
};

class SteadyStateCriterion final : public StopCriterion {
 public:
  // The particles' solid volume and mass are taken once: they do not change during a stage, and
  // their order-free sums sort a copy of every radius and mass.
  SteadyStateCriterion(const SteadyStateSettings& s, const Container& box, double target_stress,
                       const ParticleStore& particles);
  void on_step(const System& system) override;
  bool check(const System& system) override;
  std::vector<double> state() const override;
  void restore(std::span<const double> st) override;
  std::string describe() const override;

  double mean_porosity() const { return last_porosity_; }
  double mean_stress() const { return last_stress_; }

 private:
  struct Point {
    double time, porosity, stress;
  };
  SteadyStateSettings s_;
  Container box_;
  double target_stress_, solid_volume_, total_mass_;
  double sum_porosity_ = 0, sum_stress_ = 0;
  long count_ = 0;
  double last_porosity_ = 0, last_stress_ = 0;
  std::deque<Point> history_;
};

// Bulk porosity below the platen and above the floor of a box system.
double porosity_below_platen(const System& system, const Container& box, double solid_volume);

}  // namespace drpack
