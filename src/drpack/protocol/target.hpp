#pragma once
// Paper 3.4, closed: the mu_c that gives a requested Dr. The fit's inverse gives the first guess;
// each compaction is measured (porosity and Dr with their errors) and the next mu_c comes from
// every point measured so far (next_friction). The loop knows nothing of how a compaction is
// run: the caller passes it one, so the loop can be tested on synthetic points.
#include <functional>
#include <string>
#include <vector>

#include "drpack/protocol/calibrate.hpp"

namespace drpack {

struct TargetRequest {
  double dr = 0.8;
  double tolerance = 0.02;  // stop when |Dr achieved - Dr requested| <= this
  int max_iterations = 5;
};

struct MeasuredCompaction {
  double friction = 0.0;
  PorosityEstimate porosity;
  double cn = 0.0;
  DrEstimate dr;
};

struct TargetOutcome {
  std::vector<MeasuredCompaction> iterations;
  std::size_t best = 0;  // the iteration closest to the request
  bool reached = false;  // the best is within the tolerance
  std::string stop_reason;
};

using CompactAt = std::function<MeasuredCompaction(double friction)>;

// Throws InputError("target.dr") when the requested Dr is outside what the sweep covers.
TargetOutcome find_friction_for_dr(const TargetRequest& request, const PorosityLimits& limits,
                                   const CalibrationFits& fits, std::vector<CompactionPoint> sweep,
                                   const CompactAt& compact);

// The smallest Dr difference a single compaction can resolve: the median standard error of Dr
// over the measured sweep points (each measured as the target iterations will be).
double dr_resolution(std::span<const MeasuredCompaction> sweep);

}  // namespace drpack
