#include "drpack/pipeline/time_estimate.hpp"

#include "drpack/engine/rank_groups.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

#include <fmt/format.h>

namespace drpack {

namespace {

// The ranges hold the stops measured on the reference cases (the reduced box, the periodic
// cells, the full box with the paper's grading and with gradings A, B and C: docs/PERFORMANCE.md,
// "What a run will cost: the estimate before it starts"; unit/pipeline/test_time_estimate checks
// them). Settling after the fall:
constexpr TimeRange settling{0.12, 0.20};
// Under the platen, with friction and at mu_c = 0 (which creeps for longest), for a bed of up to
// 2 000 spheres; a larger bed stops later, by (spheres / 2 000)^0.2 (the power chosen so that the
// ranges hold the stops of 1 800 to 37 000 spheres): the core's error, against which the stop rule
// resolves the creep, shrinks as the core holds more grains.
constexpr TimeRange with_friction{0.09, 0.23}, frictionless{0.28, 0.80};
double later_for_more_spheres(std::size_t spheres) {
  return std::pow(std::max(1.0, static_cast<double>(spheres) / 2000.0), 0.2);
}
TimeRange scaled(const TimeRange& t, double factor) { return {t.low * factor, t.high * factor}; }
constexpr TimeRange reequilibration{0.02, 0.05};
constexpr double bulk_porosity_of_the_bed = 0.42;
constexpr int target_compactions_low = 1, target_compactions_high = 3;

std::string duration(double seconds) {
  if (seconds < 120.0) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200.0) return fmt::format("{:.0f} min", seconds / 60.0);
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

double particle_steps(double simulated, const RunEstimate& e) {
  return simulated / e.time_step * static_cast<double>(e.spheres);
}

}  // namespace

TimeRange deposition_time(const CaseConfig& c, double solid_volume, double highest_sphere_z) {
  const double bed = solid_volume / (c.box.cross_section() * (1.0 - bulk_porosity_of_the_bed));
  const double drop = std::max(0.0, highest_sphere_z - bed);
  const double g = c.material.gravity, v0 = c.deposition.initial_speed;
  const double fall = (std::sqrt(v0 * v0 + 2.0 * g * drop) - v0) / g;
  return {fall + settling.low, fall + settling.high};
}

int sweep_side_by_side(const CaseConfig& c, int lanes) {
  const int frictions = static_cast<int>(c.calibration.frictions.size());
  return std::max(1, std::min({c.calibration.parallel_runs, lanes, frictions}));
}

int run_lanes(const CaseConfig& c) {
  return c.engine.backend == EngineKind::lammps ? world_ranks() : omp_get_max_threads();
}

std::vector<std::vector<std::size_t>> plan_sweep_groups(const std::vector<double>& mus, int groups,
                                                        int ranks) {
  std::vector<std::size_t> order(mus.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto expected = [&](std::size_t k) {
    const TimeRange t = compaction_time(mus[k], 0);  // only their order counts
    return t.low + t.high;
  };
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return expected(a) > expected(b); });
  std::vector<std::vector<std::size_t>> plan(static_cast<std::size_t>(groups));
  std::vector<double> load(plan.size(), 0.0);
  const auto size = [&](int g) {
    return static_cast<double>(first_rank_of_group(g + 1, ranks, groups) -
                               first_rank_of_group(g, ranks, groups));
  };
  for (std::size_t k : order) {
    int best = 0;
    for (int g = 1; g < groups; ++g)
      if ((load[g] + expected(k)) / size(g) < (load[best] + expected(k)) / size(best)) best = g;
    load[best] += expected(k);
    plan[best].push_back(k);
  }
  return plan;
}

TimeRange compaction_time(double friction, std::size_t spheres) {
  return scaled(friction == 0.0 ? frictionless : with_friction, later_for_more_spheres(spheres));
}

RunEstimate estimate_run(const CaseConfig& c, std::size_t spheres, double solid_volume,
                         double highest_sphere_z, double time_step) {
  RunEstimate e;
  e.spheres = spheres;
  e.time_step = time_step;
  e.deposition = deposition_time(c, solid_volume, highest_sphere_z);
  for (double mu : c.calibration.frictions) {
    const TimeRange t = compaction_time(mu, spheres);
    e.sweep += t;
    e.sweep_longest = {std::max(e.sweep_longest.low, t.low), std::max(e.sweep_longest.high, t.high)};
  }
  e.on_lammps = c.engine.backend == EngineKind::lammps;
  // On drpack's engine wall_time caps it by the threads it is given.
  e.parallel_runs = sweep_side_by_side(c, e.on_lammps ? run_lanes(c) : std::numeric_limits<int>::max());
  if (c.target.dr) {
    const TimeRange one = scaled(with_friction, later_for_more_spheres(spheres));  // a target's mu_c > 0
    e.target = {target_compactions_low * one.low, target_compactions_high * one.high};
    if (c.reequilibrate) e.target += reequilibration;
  }
  return e;
}

double reference_rate_per_thread(std::size_t spheres) { return spheres < 5000 ? 0.85e7 : 1.2e7; }

TimeRange wall_time(const RunEstimate& e, double rate_per_lane, int lanes) {
  const int n = std::max(1, lanes), side_by_side = std::min(n, e.parallel_runs);  // sweep_side_by_side
  const double all_lanes = rate_per_lane * n;
  const auto at = [&](double simulated, double rate) { return particle_steps(simulated, e) / rate; };
  // The sweep's compactions share the lanes, one each at least; its longest is a floor.
  const auto sweep = [&](double summed, double longest) {
    return std::max(at(summed, rate_per_lane * side_by_side), at(longest, rate_per_lane));
  };
  return {at(e.deposition.low + e.target.low, all_lanes) + sweep(e.sweep.low, e.sweep_longest.low),
          at(e.deposition.high + e.target.high, all_lanes) + sweep(e.sweep.high, e.sweep_longest.high)};
}

std::string describe(const RunEstimate& e, int lanes) {
  const double rate = reference_rate_per_thread(e.spheres);
  const TimeRange wall = wall_time(e, rate, lanes);
  const char* lane = e.on_lammps ? "MPI rank" : "thread";
  const auto steps = [&](const TimeRange& t) {
    return fmt::format("{:.1e}-{:.1e}", particle_steps(t.low, e), particle_steps(t.high, e));
  };
  std::string text = fmt::format(
      "estimate: {} spheres at dt {:.3g} s. Particle-steps: deposition {} ({:.2f}-{:.2f} s simulated)",
      e.spheres, e.time_step, steps(e.deposition), e.deposition.low, e.deposition.high);
  if (e.sweep.high > 0.0) text += fmt::format(", sweep {}", steps(e.sweep));
  if (e.target.high > 0.0) text += fmt::format(", target {}", steps(e.target));
  text += fmt::format(
      ". At the reference machine's {:.1e} particle-steps/s per {} on {} {}(s): {} to {} of wall "
      "time (the progress lines measure this machine's rate)",
      rate, lane, lanes, lane, duration(wall.low), duration(wall.high));
  if (e.on_lammps)
    text +=
        "; that rate is drpack's own engine's per thread: the LAMMPS engine ran about 3 times slower per "
        "particle-step on one rank (docs/PERFORMANCE.md)";
  return text;
}

}  // namespace drpack
