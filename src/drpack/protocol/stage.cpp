#include "drpack/protocol/stage.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

namespace {
std::atomic<bool> stop_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "request_stop() must be async-signal-safe");
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

void request_stop() { stop_flag.store(true); }
bool stop_requested() { return stop_flag.load(std::memory_order_relaxed); }
void clear_stop() { stop_flag.store(false); }

StageOutcome run_stage(const char* name, SpecimenState& specimen, StopCriterion& criterion,
                       const std::function<std::vector<double>(const SpecimenState&)>& sample,
                       const StageLimits& limits, const StageHooks& hooks, StageState& state) {
  if (!state.criterion.empty()) criterion.restore(state.criterion);
  const auto start = Clock::now();
  auto last_checkpoint = start, last_progress = start;
  const double dt = specimen.time_step;
  const auto every = [dt](double interval) {
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
  };
  const std::uint64_t check_every = every(limits.check_interval);
  const std::uint64_t sample_every = every(limits.sample_interval);
  const std::uint64_t first_step = specimen.steps;
  const auto porosity_column =
      std::find(state.series.columns.begin(), state.series.columns.end(), "porosity");

  StageOutcome out;
  if (state.series.rows.empty()) state.series.rows.push_back(sample(specimen));
  const auto next_event = [&](std::uint64_t k) {  // the next step that samples, checks or reads a clock
    std::uint64_t n = hooks.engine->max_steps_per_advance(specimen);
    for (const std::uint64_t period : {sample_every, check_every, std::uint64_t{256}})
      n = std::min(n, period - k % period);
    const double left = (limits.max_time - specimen.time) / dt;
    return std::max<std::uint64_t>(1, std::min(n, static_cast<std::uint64_t>(std::ceil(left - 1e-9))));
  };
  while (specimen.time < limits.max_time) {
    const std::uint64_t n = next_event(specimen.steps), k = specimen.steps + n;
    // Clocks are read rarely, away from the hot loop. Samples, checks and progress lines read the
    // particles through the engine's measures; a checkpoint, a stop and the stage's end bring them
    // into the specimen (store_history, finish).
    const bool clocks = k % 256 == 0;
    const bool report = clocks && hooks.progress && since(last_progress) >= hooks.progress_every_wall_seconds;
    const bool save =
        clocks && hooks.checkpoint && since(last_checkpoint) >= hooks.checkpoint_every_wall_seconds;
    hooks.engine->advance_walls_only(specimen, n);
    criterion.on_step(specimen);
    if (k % sample_every == 0) state.series.rows.push_back(sample(specimen));
    if (k % check_every == 0 && criterion.check(specimen, *hooks.engine)) {
      out.converged = true;
      break;
    }
    if (!clocks) continue;
    if (stop_requested()) {
      state.criterion = criterion.state();
      hooks.engine->store_history(specimen);
      if (hooks.checkpoint) hooks.checkpoint(specimen, state);
      throw Interrupted(fmt::format("{} stopped at t = {:.4f} s on request{}", name, specimen.time,
                                    hooks.checkpoint ? "; its checkpoint is written" : ""));
    }
    if (report) {
      last_progress = Clock::now();
      StageProgress p{name, specimen.time, limits.max_time,
                      hooks.engine->measure(specimen, {}).kinetic_energy};
      if (porosity_column != state.series.columns.end() && !state.series.rows.empty())
        p.porosity = state.series.rows.back()[porosity_column - state.series.columns.begin()];
      p.wall_seconds = since(start);
      const double rate = (specimen.steps - first_step) * dt / std::max(p.wall_seconds, 1e-9);
      p.eta_seconds = (limits.max_time - specimen.time) / std::max(rate, 1e-30);
      p.expected_low = limits.expected_low;
      p.expected_high = limits.expected_high;
      p.eta_low_seconds = std::max(0.0, limits.expected_low - specimen.time) / std::max(rate, 1e-30);
      p.eta_high_seconds = std::max(0.0, limits.expected_high - specimen.time) / std::max(rate, 1e-30);
      hooks.progress(p);
    }
    if (save) {
      last_checkpoint = Clock::now();
      state.criterion = criterion.state();
      hooks.engine->store_history(specimen);
      hooks.checkpoint(specimen, state);
    }
  }
  hooks.engine->finish(specimen);
  if (state.series.rows.empty() || specimen.steps % sample_every != 0)
    state.series.rows.push_back(sample(specimen));
  state.criterion = criterion.state();
  out.time = specimen.time;
  out.wall_seconds = since(start);
  out.steps = specimen.steps - first_step;
  return out;
}

}  // namespace drpack
