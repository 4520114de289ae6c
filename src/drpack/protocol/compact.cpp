#include "drpack/protocol/compact.hpp"

#include <memory>

#include "drpack/core/error.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

void place_platen(System& system, const Container& box) {
  Wall* lid = find_wall(system, lid_wall);
  if (!lid) lid = find_wall(system, platen_wall);
  if (!lid) throw SimulationError("the box has no lid to turn into a platen");
  lid->name = platen_wall;
  lid->offset = -bed_height(system.particles.position, system.particles.radius);
  lid->velocity = 0.0;
  lid->area = box.cross_section();
  system.invalidate_neighbors();
  system.set_clock(0.0, 0);
}

double max_platen_speed(const System& system) { return 0.45 * system.skin() / system.time_step(); }

void set_particle_friction(System& system, double friction) {
  ContactParams p = system.particle_contact();
  p.friction = friction;
  system.set_particle_contact(p);
}

void set_wall_friction(System& system, double friction) {
  for (Wall& w : system.walls) {
    ContactParams p = w.law.params();
    p.friction = friction;
    w.law = ContactLaw(p);
  }
}

std::shared_ptr<const WallMotion> make_servo(const System& system, const ServoSettings& servo,
                                             std::function<double(double)> feed_forward) {
  ServoSettings capped = servo;
  // The controller must not outrun the neighbour skin (half of it per step at most).
  capped.max_speed = std::min(servo.max_speed, max_platen_speed(system));
  return std::make_shared<ServoPlatenMotion>(capped, std::move(feed_forward));
}

const std::vector<std::string>& platen_series_columns() {
  static const std::vector<std::string> columns{"time",
                                                "porosity",
                                                "cn",
                                                "bulk_porosity",
                                                "platen_stress",
                                                "platen_position",
                                                "kinetic_energy",
                                                "core_porosity",
                                                "core_porosity_se",
                                                "translational_kinetic_energy",
                                                "interval_platen_stress"};
  return columns;
}

StageOutcome run_under_platen(const char* stage, System& system, const Container& box,
                              std::shared_ptr<const WallMotion> platen_motion, const StageLimits& limits,
                              SteadyStateCriterion& criterion, const AnalysisSettings& analysis,
                              const StageHooks& hooks, StageState& state) {
  Wall* platen = find_wall(system, platen_wall);
  if (!platen) throw SimulationError("no platen: place_platen() first");
  platen->motion = std::move(platen_motion);
  const double solid = system.particles.solid_volume();
  state.series.columns = platen_series_columns();
  const auto sample = [&](const System& s) {
    const auto m = measure_primary(s.particles.position, s.particles.radius, analysis, box);
    double stress = 0.0, position = 0.0;
    for (const Wall& w : s.walls)
      if (w.name == platen_wall) {
        stress = w.normal_stress();
        position = -w.offset;
      }
    const auto core =
        measure_core_porosity(s.particles.position, s.particles.radius, analysis, {box, position});
    return std::vector<double>{s.time(),
                               m.porosity,
                               m.coordination_number,
                               porosity_below_platen(s, box, solid),
                               stress,
                               position,
                               s.kinetic_energy(),
                               core.porosity.value,
                               core.porosity.standard_error,
                               s.translational_kinetic_energy(),
                               criterion.last_interval_stress()};
  };
  return run_stage(stage, system, criterion, sample, limits, hooks, state);
}

StageOutcome run_compaction(System& system, const Container& box, const CompactionSettings& settings,
                            const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state) {
  SteadyStateCriterion criterion(settings.steady, box, settings.servo.target_stress, system.particles,
                                 analysis);
  return run_under_platen("compact", system, box, make_servo(system, settings.servo), settings.limits,
                          criterion, analysis, hooks, state);
}

}  // namespace drpack
