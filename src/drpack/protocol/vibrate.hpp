#pragma once
// The real vibration table the paper compares QVC with (3.2): the floor moves as
// z(t) = A sin(2 pi f t) (0.64 mm, 60 Hz) under a 14 kPa surcharge, friction unchanged.
#include "drpack/protocol/compact.hpp"

namespace drpack {

enum class PlatenKind { riding_dead_load, riding_servo, dead_load, servo };

struct VibrationSettings {
  double amplitude = 0.64e-3;  // m
  double frequency = 60.0;     // Hz
  // The surcharge:
  // - riding_dead_load (default): the lab's dead weight, mass sigma A / g, riding with the table
  //   (physics/dead_load_platen.hpp): its cycle-mean stress is the set stress by momentum balance;
  // - riding_servo: the compaction's servo riding with the table (feed-forward of the table's
  //   velocity, the servo corrects the stress). Its gain falls as contacts are made, so the
  //   squeezed half of each cycle counts less than the released half, and the cycle mean settles
  //   above the target (measured: docs/RESULTS.md, "The densest state: the vibration table at
  //   14 kPa against QVC mu_c = 0");
  // - dead_load: a free platen of mass sigma A / g (at the paper's 9.3 g the bed and platen are
  //   thrown every cycle);
  // - servo: the plain servo (cannot follow 60 Hz: the bed is squeezed every cycle, far above the
  //   set stress; measured: docs/RESULTS.md, "Measured on earlier versions only").
  PlatenKind platen = PlatenKind::riding_dead_load;
  ServoSettings servo;  // target_stress sets the surcharge in both cases
  // Checks once per period so the averages cover whole cycles.
  StageLimits limits{5.0, 1.0 / 60.0, 0.25 / 60.0};
  // The trend is fitted over 5 s: the table densifies for tens of seconds (the paper's took 25 s),
  // and a 1 s window read the reduced box's core as steady while it still fell (measured:
  // docs/RESULTS.md, "The densest state: the vibration table at 14 kPa against QVC mu_c = 0",
  // its paragraph on the stop rule's window).
  SteadyStateSettings steady{5.0, 0.25, 0.05, INFINITY};
};

// The surcharge's motion for settings.platen (the platen must be placed).
std::shared_ptr<const WallMotion> platen_motion(SpecimenState& specimen, const Container& box,
                                                const Wall& floor, const VibrationSettings& settings);

StageOutcome run_vibration(SpecimenState& specimen, const Container& box, const VibrationSettings& settings,
                           const AnalysisSettings& analysis, const StageHooks& hooks, StageState& state);

}  // namespace drpack
