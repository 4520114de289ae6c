#include "drpack/protocol/calibrate.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

PaperFit porosity_fit_in_paper_form(const ExponentialFit& f) { return {f.a, -f.b, -f.c, f.r2}; }
PaperFit cn_fit_in_paper_form(const ExponentialFit& f) { return {f.a, f.b, -f.c, f.r2}; }

CalibrationFits fit_sweep(std::span<const CompactionPoint> sweep) {
  std::vector<double> mu, n, cn, sigma;
  bool weighted = true;
  for (const auto& p : sweep) {
    mu.push_back(p.friction);
    n.push_back(p.porosity);
    cn.push_back(p.cn);
    sigma.push_back(p.porosity_standard_error);
    weighted = weighted && std::isfinite(p.porosity_standard_error) && p.porosity_standard_error > 0.0;
  }
  if (!weighted) sigma.clear();
  return {fit_exponential(mu, n, sigma), fit_exponential(mu, cn)};
}

namespace {
std::pair<double, double> swept_range(std::span<const CompactionPoint> sweep) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : sweep) {
    lo = std::min(lo, p.friction);
    hi = std::max(hi, p.friction);
  }
  return {lo, hi};
}

// The fit's inverse, extended linearly beyond its range so it is defined for every porosity
// between the measured extremes.
double fit_scale(const CalibrationFits& f, double porosity, double mu_hi) {
  const double n_hi = f.porosity(mu_hi);
  if ((porosity - f.porosity.a) / f.porosity.b > 0.0 && porosity < n_hi) return f.porosity.inverse(porosity);
  return mu_hi + (porosity - n_hi);
}
}  // namespace

double friction_from_fit(const CalibrationFits& fits, std::span<const CompactionPoint> sweep, double target) {
  double n_lo = INFINITY, n_hi = -INFINITY;
  for (const auto& p : sweep) {
    n_lo = std::min(n_lo, p.porosity);
    n_hi = std::max(n_hi, p.porosity);
  }
  if (target < n_lo || target > n_hi)
    throw InputError("target.dr", fmt::format("the porosity {:.4f} it asks for is outside what the "
                                              "calibration covers ({:.4f} to {:.4f})",
                                              target, n_lo, n_hi));
  const auto [mu_lo, mu_hi] = swept_range(sweep);
  double mu = mu_lo;
  if ((target - fits.porosity.a) / fits.porosity.b > 0.0) mu = fits.porosity.inverse(target);
  return std::clamp(mu, mu_lo, mu_hi);
}

double next_friction(const CalibrationFits& fits, std::span<const CompactionPoint> measured, double target) {
  const auto [mu_lo, mu_hi] = swept_range(measured);
  // Near mu_c = 0 one compaction scatters by more than the steps between nearby mu_c, so the
  // measured n(mu) need not be monotonic. A bracket is any point at or below the target porosity
  // with a lower mu_c than a point at or above it; the tightest one is the best local knowledge.
  const CompactionPoint* below = nullptr;
  const CompactionPoint* above = nullptr;
  for (const auto& p : measured)
    for (const auto& q : measured)
      if (p.porosity <= target && q.porosity >= target && q.friction > p.friction &&
          (!below || q.friction - p.friction < above->friction - below->friction))
        below = &p, above = &q;
  if (below) {
    const double g_b = fit_scale(fits, below->porosity, mu_hi);
    const double g_a = fit_scale(fits, above->porosity, mu_hi);
    const double g_t = fit_scale(fits, target, mu_hi);
    const double t = g_a != g_b ? (g_t - g_b) / (g_a - g_b) : 0.5;
    // Kept off the ends (a safeguarded secant): every iteration tries a new mu_c inside the bracket.
    return below->friction + std::clamp(t, 0.1, 0.9) * (above->friction - below->friction);
  }
  const CompactionPoint& last = measured.back();
  const double shifted = target - (last.porosity - fits.porosity(last.friction));
  return std::clamp(fit_scale(fits, shifted, mu_hi), mu_lo, mu_hi);
}

}  // namespace drpack
