#include "drpack/protocol/deposit.hpp"

#include <fmt/format.h>

#include "drpack/analysis/porosity.hpp"

namespace drpack {

void prepare_deposition(SpecimenState& specimen, const DepositionSettings& settings) {
  for (auto& v : specimen.particles.velocity) v = {0.0, 0.0, -settings.initial_speed};
  for (auto& w : specimen.particles.angular_velocity) w = {};
  specimen.time = 0.0;
  specimen.steps = 0;
}

const SeriesLayout<DepositionSample>& deposition_series() {
  using S = DepositionSample;
  static const SeriesLayout<S> layout{
      "deposition",
      {{"time", &S::time, "the stage's simulated time, s"},
       {"kinetic_energy", &S::kinetic_energy, "translational and rotational kinetic energy, J"},
       {"porosity", &S::porosity, "porosity in the stated measurement sphere"},
       {"cn", &S::cn, "mean CN of the sphere's centres"},
       {"bed_height", &S::bed_height, "the bed's highest point, m"},
       {"unbalanced_force_ratio", &S::unbalanced_force_ratio,
        "mean unbalanced force over mean contact force"},
       {"core_porosity", &S::core_porosity, "the core's porosity"},
       {"core_porosity_se", &S::core_porosity_se, "its standard error from the sub-blocks"},
       {"translational_kinetic_energy", &S::translational_kinetic_energy,
        "kinetic energy of the centres' motion alone, J (what the stop rule tests)"}}};
  return layout;
}

StageOutcome run_deposition(SpecimenState& specimen, const Container& box, const DepositionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state) {
  SteadyStateCriterion criterion(settings.settled, box, std::nullopt, specimen.particles, analysis);
  state.series.columns = deposition_series().names();
  const GrainSizes sizes = grain_sizes(specimen.particles.radius);
  const auto sample = [&](const SpecimenState& s) {
    const StateMeasures m = measure_stage(*hooks.engine, s, analysis, box, sizes, true);
    return DepositionSample{.time = s.time,
                            .kinetic_energy = m.kinetic_energy,
                            .porosity = m.sphere.porosity,
                            .cn = m.sphere.coordination_number,
                            .bed_height = m.bed_height,
                            .unbalanced_force_ratio = m.unbalanced_force_ratio,
                            .core_porosity = m.core.porosity.value,
                            .core_porosity_se = m.core.porosity.standard_error,
                            .translational_kinetic_energy = m.translational_kinetic_energy};
  };
  return run_stage("deposit", specimen, criterion, deposition_series().sampler(sample), settings.limits,
                   hooks, state);
}

}  // namespace drpack
