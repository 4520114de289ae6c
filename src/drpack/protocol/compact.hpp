#pragma once
// Quasi-vibration compaction (paper 3.2): from the loose state, a servo platen holds 14 kPa on
// the bed while the inter-particle friction is reduced to mu_c (walls keep theirs); mu_c = 0
// gives the densest state n_min. Afterwards the material friction can be restored and the
// specimen re-equilibrated under the same stress.
#include <memory>

#include "drpack/analysis/packing.hpp"
#include "drpack/physics/servo_platen.hpp"
#include "drpack/protocol/series_layout.hpp"
#include "drpack/protocol/steady_state.hpp"

namespace drpack {

// mu_c is the specimen's own (set_particle_friction), not a setting of the stage.
struct CompactionSettings {
  ServoSettings servo;
  StageLimits limits{2.0, 1.0e-3, 5.0e-3};
  SteadyStateSettings steady;
};

// The lid becomes the platen, placed on the highest sphere; clock reset to zero.
void place_platen(SpecimenState& specimen, const Container& box);
// How fast a platen may move: half the neighbour skin per step, with a margin.
double max_platen_speed(const SpecimenState& specimen);
// Sets the inter-particle friction (the walls keep theirs).
void set_particle_friction(SpecimenState& specimen, double friction);
// Sets every wall's friction with the grains (the floor, the platen and the sides).
void set_wall_friction(SpecimenState& specimen, double friction);

// The servo for this specimen: speed capped by the neighbour skin, typical particle mass for eta_n.
std::shared_ptr<const WallMotion> make_servo(const SpecimenState& specimen, const ServoSettings& servo,
                                             std::function<double(double)> feed_forward = {});

// One row of the time series (series.csv) of every stage under the platen; its columns:
// platen_series().
struct PlatenSample {
  double time, porosity, cn, bulk_porosity, platen_stress, platen_position, kinetic_energy, core_porosity,
      core_porosity_se, translational_kinetic_energy, interval_platen_stress;
};
const SeriesLayout<PlatenSample>& platen_series();

// Runs with `platen_motion` on the platen; `stage` names the progress lines. Works for a fresh or
// a restored specimen.

StageOutcome run_under_platen(const char* stage, SpecimenState& specimen, const Container& box,
                              std::shared_ptr<const WallMotion> platen_motion, const StageLimits& limits,
                              SteadyStateCriterion& criterion, const AnalysisSettings& analysis,
                              const StageHooks& hooks, StageState& state);

StageOutcome run_compaction(SpecimenState& specimen, const Container& box, const CompactionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state);

}  // namespace drpack
