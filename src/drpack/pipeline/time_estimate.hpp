#pragma once
// What a run will cost, said before it runs. Each stage ends when its stop rule finds the state
// resolved, which no formula knows in advance, so the simulated time of each stage is a range: the
// stops measured on the reference cases (docs/PERFORMANCE.md, "What a run will cost"). Times in
// particle-steps follow from the spheres and the time step; wall time from a rate, which is the
// reference machine's before the run and the measured one in the progress line.
#include <cstddef>
#include <string>
#include <vector>

#include "drpack/io/case_config.hpp"

namespace drpack {

struct TimeRange {
  double low = 0.0, high = 0.0;  // s
  TimeRange& operator+=(const TimeRange& o) {
    low += o.low;
    high += o.high;
    return *this;
  }
};

// The deposition: the fall of the highest sphere onto the bed it will form (its height from the
// solid volume at a bulk porosity of 0.42), then the settling measured after it.
TimeRange deposition_time(const CaseConfig& c, double solid_volume, double highest_sphere_z);
// One compaction of a bed of `spheres` under the platen at friction mu (mu = 0 creeps for
// longest; a larger bed stops later).
TimeRange compaction_time(double friction, std::size_t spheres);

struct RunEstimate {
  std::size_t spheres = 0;
  double time_step = 0.0;
  TimeRange deposition, sweep, target;  // simulated; the sweep summed over its compactions
  TimeRange sweep_longest;              // the sweep's longest compaction (its critical path)
  int parallel_runs = 1;                // sweep compactions side by side at most (sweep_side_by_side)
  bool on_lammps = false;               // the rate is drpack's engine's; LAMMPS runs slower
};

// How many of the sweep's compactions run side by side (Pipeline::sweep): calibration.parallel_runs,
// at most one per lane and one per friction. A lane is a thread on drpack's engine, an MPI rank on
// LAMMPS's (a group of ranks runs each; outside mpirun, one compaction at a time).
int sweep_side_by_side(const CaseConfig& c, int lanes);
// This process's lanes for case `c`: its OpenMP threads on drpack's engine, the MPI ranks of the
// world on LAMMPS's (one outside mpirun), whatever OMP_NUM_THREADS says there.
int run_lanes(const CaseConfig& c);
// Which of `frictions` (by index) each of `groups` groups of `ranks` MPI ranks runs
// (rank_groups.hpp): the longest expected first (mu_c = 0 takes about three times a compaction
// with friction), each to the group that would end it first for its ranks. The same frictions
// and ranks always give the same plan.
std::vector<std::vector<std::size_t>> plan_sweep_groups(const std::vector<double>& frictions, int groups,
                                                        int ranks);

RunEstimate estimate_run(const CaseConfig& c, std::size_t spheres, double solid_volume,
                         double highest_sphere_z, double time_step);

// Wall seconds, low and high, at `rate_per_lane` particle-steps/s per lane on `lanes` (run_lanes).
TimeRange wall_time(const RunEstimate& e, double rate_per_lane, int lanes);

// The reference machine's engine rate per thread with every thread busy, particle-steps/s, for
// the estimate before a run: the 2-core VM's, from its stages and its 2-thread benchmark up to
// 917k spheres, a lower rate for small beds (measured: docs/PERFORMANCE.md, "What a run will
// cost: the estimate before it starts").
double reference_rate_per_thread(std::size_t spheres);

// One log line: particle-steps of each part and the wall time at the reference rate on `lanes`.
std::string describe(const RunEstimate& e, int lanes);

}  // namespace drpack
