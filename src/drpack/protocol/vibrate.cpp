#include "drpack/protocol/vibrate.hpp"

#include <cmath>
#include <memory>

#include "drpack/core/error.hpp"
#include "drpack/physics/dead_load_platen.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

// The riding surcharge's own motion decays within one cycle of the table (e-folding 1 / (2 pi f),
// 2.7 ms at 60 Hz), so a cycle's impacts are gone by the next one: undamped, the surcharge
// bounced on the bed at subharmonics of the table and its cycle means swung far from the set
// stress on the small test box (measured: docs/RESULTS.md, "The densest state: the vibration
// table at 14 kPa against QVC mu_c = 0", its paragraph on the surcharge model). The dashpot acts
// on the velocity relative to the table, whose mean is the bed's slow settling: it shifts the
// cycle-mean stress by (2 pi f) v_settle / g, about 0.4 % for 0.1 mm/s.
namespace {
double riding_damping_rate(double frequency) { return 2.0 * M_PI * frequency; }
}  // namespace

std::shared_ptr<const WallMotion> platen_motion(SpecimenState& specimen, const Container& box,
                                                const Wall& floor, const VibrationSettings& settings) {
  if (settings.platen == PlatenKind::servo) return make_servo(specimen, settings.servo);
  const Wall* platen = find_wall(specimen, platen_wall);
  if (!platen) throw SimulationError("no platen: place_platen() first");
  // The floor's velocity (A w cos(w t) along its normal) seen along the platen's normal.
  const double omega = 2.0 * M_PI * settings.frequency;
  const double a = dot(floor.normal, platen->normal) * settings.amplitude;
  const auto table_velocity = [=](double t) { return a * omega * std::cos(omega * t); };
  if (settings.platen == PlatenKind::riding_servo)
    return make_servo(specimen, settings.servo, table_velocity);
  const double g_n = dot(specimen.gravity, platen->normal);
  if (!(g_n > 0.0)) throw SimulationError("a dead-load platen needs gravity pushing it onto the bed");
  const double mass = settings.servo.target_stress * box.cross_section() / g_n;
  if (settings.platen == PlatenKind::riding_dead_load)
    return std::make_shared<DeadLoadMotion>(mass, g_n, max_platen_speed(specimen), table_velocity,
                                            riding_damping_rate(settings.frequency));
  return std::make_shared<DeadLoadMotion>(mass, g_n, max_platen_speed(specimen));
}

StageOutcome run_vibration(SpecimenState& specimen, const Container& box, const VibrationSettings& settings,
                           const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state) {
  Wall* floor = find_wall(specimen, floor_wall);
  if (!floor) throw SimulationError("the box has no floor to vibrate");
  // The table starts at its rest position at t = 0 of the stage clock.
  floor->motion = std::make_shared<SinusoidalMotion>(0.0, settings.amplitude, settings.frequency, 0.0);
  SteadyStateCriterion criterion(settings.steady, box, settings.servo.target_stress, specimen.particles,
                                 analysis);
  return run_under_platen("vibrate", specimen, box, platen_motion(specimen, box, *floor, settings),
                          settings.limits, criterion, analysis, hooks, state);
}

}  // namespace drpack
