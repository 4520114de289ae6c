#include "drpack/protocol/deposit.hpp"

#include <fmt/format.h>

#include "drpack/analysis/porosity.hpp"

namespace drpack {

bool RestCriterion::check(const System& system) {
  const double ke = system.translational_kinetic_energy();
  peak_ = std::max(peak_, ke);
  const bool quiet = ke <= s_.kinetic_energy_fraction * peak_ &&
                     system.unbalanced_force_ratio() <= s_.max_unbalanced_force_ratio;
  if (!quiet) {
    held_since_ = -1.0;
    return false;
  }
  if (held_since_ < 0.0) held_since_ = system.time();
  return system.time() - held_since_ >= s_.hold_time;
}

std::string RestCriterion::describe() const {
  return fmt::format(
      "kinetic energy <= {:g} x its peak and mean unbalanced force <= {:g} x mean "
      "weight, held for {:g} s",
      s_.kinetic_energy_fraction, s_.max_unbalanced_force_ratio, s_.hold_time);
}

void prepare_deposition(System& system, const DepositionSettings& settings) {
  for (auto& v : system.particles.velocity) v = {0.0, 0.0, -settings.initial_speed};
  for (auto& w : system.particles.angular_velocity) w = {};
  system.set_clock(0.0, 0);
}

StageOutcome run_deposition(System& system, const DepositionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state) {
  RestCriterion criterion(settings.rest);
  state.series.columns = {"time", "kinetic_energy", "porosity", "cn", "bed_height", "unbalanced_force_ratio"};
  const auto sample = [&](const System& s) {
    const auto m = measure_primary(s.particles.position, s.particles.radius, analysis);
    return std::vector<double>{s.time(),
                               s.kinetic_energy(),
                               m.porosity,
                               m.coordination_number,
                               bed_height(s.particles.position, s.particles.radius),
                               s.unbalanced_force_ratio()};
  };
  return run_stage("deposit", system, criterion, sample, settings.limits, hooks, state);
}

}  // namespace drpack
