#include "drpack/protocol/target.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace drpack {

TargetOutcome find_friction_for_dr(const TargetRequest& request, const PorosityLimits& limits,
                                   const CalibrationFits& fits, std::vector<CompactionPoint> points,
                                   const CompactAt& compact) {
  const double n_target = porosity_for_relative_density(limits, request.dr);
  double mu = friction_from_fit(fits, points, n_target);
  TargetOutcome out;
  const auto miss = [&](const MeasuredCompaction& m) { return std::fabs(m.dr.value - request.dr); };
  for (int k = 1; k <= request.max_iterations; ++k) {
    const MeasuredCompaction m = compact(mu);
    out.iterations.push_back(m);
    spdlog::info(
        "target Dr {:.3f}: iteration {} mu_c = {:.5f} gives n = {:.4f} +- {:.4f}, Dr = {:.3f} +- {:.3f}",
        request.dr, k, mu, m.porosity.value, m.porosity.standard_error, m.dr.value, m.dr.standard_error);
    if (miss(m) < miss(out.iterations[out.best])) out.best = out.iterations.size() - 1;
    if (miss(m) <= request.tolerance) {
      out.reached = true;
      out.stop_reason = fmt::format("within the tolerance {:g} after {} compaction(s)", request.tolerance, k);
      return out;
    }
    points.push_back({mu, m.porosity.value, m.cn});
    const double next = next_friction(fits, points, n_target);
    const bool repeat = std::any_of(points.begin(), points.end(), [&](const CompactionPoint& p) {
      return std::fabs(p.friction - next) < 1e-6;
    });
    if (repeat) {
      out.stop_reason = fmt::format("the loop proposes an already measured mu_c = {:.5f}", next);
      spdlog::warn("target: {}; stopping", out.stop_reason);
      return out;
    }
    mu = next;
  }
  out.stop_reason = fmt::format("{} compactions without reaching the tolerance {:g}", request.max_iterations,
                                request.tolerance);
  return out;
}

double dr_resolution(std::span<const MeasuredCompaction> sweep) {
  std::vector<double> se;
  for (const auto& m : sweep)
    if (std::isfinite(m.dr.standard_error)) se.push_back(m.dr.standard_error);
  if (se.empty()) return std::nan("");
  std::sort(se.begin(), se.end());
  const std::size_t h = se.size() / 2;
  return se.size() % 2 ? se[h] : 0.5 * (se[h - 1] + se[h]);
}

}  // namespace drpack
