#include "drpack/analysis/relative_density.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

void validate(const PorosityLimits& l) {
  if (!(l.n_min > 0.0 && l.n_min < l.n_max && l.n_max < 1.0))
    throw InputError(
        "porosity_limits",
        fmt::format("need 0 < n_min < n_max < 1, got n_min = {:.4f}, n_max = {:.4f}", l.n_min, l.n_max));
}

double relative_density(const PorosityLimits& l, double n) {
  validate(l);
  return (l.n_max - n) * (1.0 - l.n_min) / ((l.n_max - l.n_min) * (1.0 - n));
}

double porosity_for_relative_density(const PorosityLimits& l, double dr) {
  validate(l);
  if (!(dr >= 0.0 && dr <= 1.0)) throw InputError("target.dr", fmt::format("must be in [0, 1], got {}", dr));
  const double k = dr * (l.n_max - l.n_min);
  const double s = 1.0 - l.n_min;
  return (s * l.n_max - k) / (s - k);
}

DrEstimate relative_density(const PorosityEstimate& n_max, const PorosityEstimate& n_min,
                            const PorosityEstimate& n, const PorosityCovariances& cov) {
  const PorosityLimits l{n_max.value, n_min.value};
  const double a = l.n_max, b = l.n_min, x = n.value;
  const double range = a - b;
  // dDr/dn_max, dDr/dn_min, dDr/dn of Dr = (a - x)(1 - b) / ((a - b)(1 - x)).
  const double g_a = (1.0 - b) * (x - b) / ((1.0 - x) * range * range);
  const double g_b = (a - x) * (1.0 - a) / ((1.0 - x) * range * range);
  const double g_x = -(1.0 - b) * (1.0 - a) / (range * (1.0 - x) * (1.0 - x));
  const double s_a = n_max.standard_error, s_b = n_min.standard_error, s_x = n.standard_error;
  const double var = g_a * g_a * s_a * s_a + g_b * g_b * s_b * s_b + g_x * g_x * s_x * s_x +
                     2.0 * (g_a * g_b * cov.max_min + g_a * g_x * cov.max_n + g_b * g_x * cov.min_n);
  return {relative_density(l, x), std::sqrt(std::max(0.0, var))};
}

}  // namespace drpack
