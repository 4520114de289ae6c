#pragma once
// Paper 3.1 step (2): the spheres fall under gravity with an initial downward speed (0.8 m/s,
// the speed of soil poured from 2-5 cm) and settle; the settled state is the loosest, n_max.
#include "drpack/analysis/packing.hpp"
#include "drpack/protocol/series_layout.hpp"
#include "drpack/protocol/stage.hpp"
#include "drpack/protocol/steady_state.hpp"

namespace drpack {

struct DepositionSettings {
  double initial_speed = 0.8;  // m/s, downward
  StageLimits limits{3.0, 1.0e-3, 5.0e-3};
  // Settled: the core porosity resolved and the bed quiet (no platen, so no stress test). A
  // specific kinetic energy of 1e-5 J/kg is an r.m.s. speed of 4.5 mm/s; the loose core porosity
  // hardly moves after such a stop (measured: docs/RESULTS.md, "Time to specimen: stop when the
  // state is resolved").
  SteadyStateSettings settled{0.02, 0.25, 0.0, 1.0e-5};
};

// Fresh start: every sphere gets the initial velocity; the stage clock starts at zero.
void prepare_deposition(SpecimenState& specimen, const DepositionSettings& settings);

// One row of the deposition's time series (series.csv); its columns: deposition_series().
struct DepositionSample {
  double time, kinetic_energy, porosity, cn, bed_height, unbalanced_force_ratio, core_porosity,
      core_porosity_se, translational_kinetic_energy;
};
const SeriesLayout<DepositionSample>& deposition_series();

StageOutcome run_deposition(SpecimenState& specimen, const Container& box, const DepositionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state);

}  // namespace drpack
