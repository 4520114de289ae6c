#include "drpack/protocol/deposit.hpp"

#include <fmt/format.h>

#include "drpack/analysis/porosity.hpp"

namespace drpack {

void prepare_deposition(System& system, const DepositionSettings& settings) {
  for (auto& v : system.particles.velocity) v = {0.0, 0.0, -settings.initial_speed};
  for (auto& w : system.particles.angular_velocity) w = {};
  system.set_clock(0.0, 0);
}

const std::vector<std::string>& deposition_series_columns() {
  static const std::vector<std::string> columns{"time",
                                                "kinetic_energy",
                                                "porosity",
                                                "cn",
                                                "bed_height",
                                                "unbalanced_force_ratio",
                                                "core_porosity",
                                                "core_porosity_se",
                                                "translational_kinetic_energy"};
  return columns;
}

StageOutcome run_deposition(System& system, const Container& box, const DepositionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state) {
  SteadyStateCriterion criterion(settings.settled, box, std::nullopt, system.particles, analysis);
  state.series.columns = deposition_series_columns();
  const auto sample = [&](const System& s) {
    const auto m = measure_primary(s.particles.position, s.particles.radius, analysis, box);
    const auto core = measure_core_porosity(s.particles.position, s.particles.radius, analysis, {box, {}});
    return std::vector<double>{s.time(),
                               s.kinetic_energy(),
                               m.porosity,
                               m.coordination_number,
                               bed_height(s.particles.position, s.particles.radius),
                               s.unbalanced_force_ratio(),
                               core.porosity.value,
                               core.porosity.standard_error,
                               s.translational_kinetic_energy()};
  };
  return run_stage("deposit", system, criterion, sample, settings.limits, hooks, state);
}

}  // namespace drpack
