#include "drpack/protocol/vibrate.hpp"

#include <memory>

#include "drpack/core/error.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

StageOutcome run_vibration(System& system, const Container& box, const VibrationSettings& settings,
                           const AnalysisSettings& analysis, const StageHooks& hooks,
                           StageState& state) {
  Wall* floor = find_wall(system, floor_wall);
  if (!floor) throw SimulationError("the box has no floor to vibrate");
  // The table starts at its rest position at t = 0 of the stage clock.
  floor->motion = std::make_shared<SinusoidalMotion>(0.0, settings.amplitude, settings.frequency, 0.0);
  SteadyStateCriterion criterion(settings.steady, box, settings.servo.target_stress,
                                 system.particles.solid_volume());
  return run_under_platen("vibrate", system, box, settings.servo, settings.limits, criterion,
                          analysis, hooks, state);
}

}  // namespace drpack
