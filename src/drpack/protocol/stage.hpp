#pragma once
// The time loop of every protocol stage: step until a stop criterion holds or the maximum
// simulated time is reached, sampling a time series, reporting progress and taking checkpoints
// through hooks (the protocol layer knows nothing of files).
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "drpack/engine/own_engine.hpp"

namespace drpack {

struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

class StopCriterion {
 public:
  virtual ~StopCriterion() = default;
  virtual void on_step(const SpecimenState&) {}
  // Called every check interval; true when the stage has converged. The particles are read
  // through `engine`'s measures (the specimen's may not be current).
  virtual bool check(const SpecimenState& specimen, const Engine& engine) = 0;
  // The criterion's memory, for checkpoints.
  virtual std::vector<double> state() const = 0;
  virtual void restore(std::span<const double> state) = 0;
  virtual std::string describe() const = 0;
};

// What a resumed stage continues from; empty for a fresh one.
struct StageState {
  std::vector<double> criterion;
  TimeSeries series;
};

struct StageProgress {
  const char* stage = "";
  double time = 0.0, max_time = 0.0;
  double kinetic_energy = 0.0;
  double porosity = 0.0;  // last sample
  double wall_seconds = 0.0;
  double eta_seconds = 0.0;  // to max_time at the current rate: an upper bound
  // To the range where the stop is expected (StageLimits), at the current rate; 0 when unknown
  // or passed.
  double expected_low = 0.0, expected_high = 0.0;  // s simulated
  double eta_low_seconds = 0.0, eta_high_seconds = 0.0;
};

struct StageHooks {
  // Who advances the specimen, in blocks of up to its max_steps_per_advance() (one step for
  // drpack's own engine); the criterion sees the state between blocks.
  std::shared_ptr<Engine> engine = std::make_shared<OwnEngine>();
  std::function<void(const SpecimenState&, const StageState&)> checkpoint;
  double checkpoint_every_wall_seconds = 60.0;  // as output.checkpoint_interval's default
  std::function<void(const StageProgress&)> progress;
  double progress_every_wall_seconds = 1.0;
};

struct StageLimits {
  double max_time = 1.0;  // s of simulated time (stage clock)
  // s between criterion checks. 2 ms: the interval the stop rule's evidence was sampled at
  // (docs/RESULTS.md). Each check measures the core's exact solid volume: at 1 ms, before its
  // closed forms, that was the largest cost after the pairs, and the closed forms made it small
  // (measured: docs/PERFORMANCE.md, "A step 1.6 times longer: the wall dashpots centred" and "The
  // core measured in closed form").
  double check_interval = 2.0e-3;
  double sample_interval = 5.0e-3;  // s between time-series rows
  // Where the stop is expected, s simulated (a range, for the progress line's ETA; not a limit);
  // 0: unknown.
  double expected_low = 0.0, expected_high = 0.0;
};

struct StageOutcome {
  bool converged = false;
  double time = 0.0;          // simulated, at the end
  double wall_seconds = 0.0;  // this run (not counting earlier sessions)
  std::uint64_t steps = 0;
};

// A process-wide request to stop, safe to make from a signal handler: the running stage writes
// its checkpoint at the next clock read (every 256 steps) and throws Interrupted.
void request_stop();
bool stop_requested();
// Withdraws a request once its stage has stopped, so that a process that runs on after an
// interruption (the Python module) can start the next run.
void clear_stop();

// sample(specimen) returns one row of `state.series` (columns set by the caller), reading the
// particles through hooks.engine->measure(); its column "porosity", when present, is shown in
// progress lines. The stage clock is specimen.time.
StageOutcome run_stage(const char* name, SpecimenState& specimen, StopCriterion& criterion,
                       const std::function<std::vector<double>(const SpecimenState&)>& sample,
                       const StageLimits& limits, const StageHooks& hooks, StageState& state);

}  // namespace drpack
