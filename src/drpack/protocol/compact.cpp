#include "drpack/protocol/compact.hpp"

#include <memory>

#include "drpack/core/error.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

void place_platen(SpecimenState& specimen, const Container& box) {
  Wall* lid = find_wall(specimen, lid_wall);
  if (!lid) lid = find_wall(specimen, platen_wall);
  if (!lid) throw SimulationError("the box has no lid to turn into a platen");
  lid->name = platen_wall;
  lid->offset = -bed_height(specimen.particles.position, specimen.particles.radius);
  lid->velocity = 0.0;
  lid->area = box.cross_section();
  specimen.rearranged = true;
  specimen.time = 0.0;
  specimen.steps = 0;
}

double max_platen_speed(const SpecimenState& specimen) { return 0.45 * specimen.skin / specimen.time_step; }

void set_particle_friction(SpecimenState& specimen, double friction) {
  ContactParams p = specimen.particle_law.params();
  p.friction = friction;
  specimen.particle_law = ContactLaw(p);
}

void set_wall_friction(SpecimenState& specimen, double friction) {
  for (Wall& w : specimen.walls) {
    ContactParams p = w.law.params();
    p.friction = friction;
    w.law = ContactLaw(p);
  }
}

std::shared_ptr<const WallMotion> make_servo(const SpecimenState& specimen, const ServoSettings& servo,
                                             std::function<double(double)> feed_forward) {
  ServoSettings capped = servo;
  // The controller must not outrun the neighbour skin (half of it per step at most).
  capped.max_speed = std::min(servo.max_speed, max_platen_speed(specimen));
  return std::make_shared<ServoPlatenMotion>(capped, std::move(feed_forward));
}

const SeriesLayout<PlatenSample>& platen_series() {
  using S = PlatenSample;
  static const SeriesLayout<S> layout{
      "under the platen (compaction, target, re-equilibration, vibration table)",
      {{"time", &S::time, "the stage's simulated time, s"},
       {"porosity", &S::porosity, "porosity in the stated measurement sphere"},
       {"cn", &S::cn, "mean CN of the sphere's centres"},
       {"bulk_porosity", &S::bulk_porosity, "porosity of the container below the platen"},
       {"platen_stress", &S::platen_stress, "the platen's normal stress, Pa"},
       {"platen_position", &S::platen_position, "the platen's height, m"},
       {"kinetic_energy", &S::kinetic_energy, "translational and rotational kinetic energy, J"},
       {"core_porosity", &S::core_porosity, "the core's porosity"},
       {"core_porosity_se", &S::core_porosity_se, "its standard error from the sub-blocks"},
       {"translational_kinetic_energy", &S::translational_kinetic_energy,
        "kinetic energy of the centres' motion alone, J (what the stop rule tests: at mu_c = 0 no "
        "contact damps the spin)"},
       {"interval_platen_stress", &S::interval_platen_stress,
        "the platen's stress averaged over the stop rule's last check interval, Pa"}}};
  return layout;
}

StageOutcome run_under_platen(const char* stage, SpecimenState& specimen, const Container& box,
                              std::shared_ptr<const WallMotion> platen_motion, const StageLimits& limits,
                              SteadyStateCriterion& criterion, const AnalysisSettings& analysis,
                              const StageHooks& hooks, StageState& state) {
  Wall* platen = find_wall(specimen, platen_wall);
  if (!platen) throw SimulationError("no platen: place_platen() first");
  platen->motion = std::move(platen_motion);
  const double solid = specimen.particles.solid_volume();
  state.series.columns = platen_series().names();
  const GrainSizes sizes = grain_sizes(specimen.particles.radius);
  const auto sample = [&](const SpecimenState& s) {
    const StateMeasures m = measure_stage(*hooks.engine, s, analysis, box, sizes, true);
    double stress = 0.0, position = 0.0;
    for (const Wall& w : s.walls)
      if (w.name == platen_wall) {
        stress = w.normal_stress();
        position = -w.offset;
      }
    return PlatenSample{.time = s.time,
                        .porosity = m.sphere.porosity,
                        .cn = m.sphere.coordination_number,
                        .bulk_porosity = porosity_below_platen(s, box, solid),
                        .platen_stress = stress,
                        .platen_position = position,
                        .kinetic_energy = m.kinetic_energy,
                        .core_porosity = m.core.porosity.value,
                        .core_porosity_se = m.core.porosity.standard_error,
                        .translational_kinetic_energy = m.translational_kinetic_energy,
                        .interval_platen_stress = criterion.last_interval_stress()};
  };
  return run_stage(stage, specimen, criterion, platen_series().sampler(sample), limits, hooks, state);
}

StageOutcome run_compaction(SpecimenState& specimen, const Container& box, const CompactionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state) {
  SteadyStateCriterion criterion(settings.steady, box, settings.servo.target_stress, specimen.particles,
                                 analysis);
  return run_under_platen("compact", specimen, box, make_servo(specimen, settings.servo), settings.limits,
                          criterion, analysis, hooks, state);
}

}  // namespace drpack
