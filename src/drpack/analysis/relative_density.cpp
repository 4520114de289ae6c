#include "drpack/analysis/relative_density.hpp"

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

void validate(const PorosityLimits& l) {
  if (!(l.n_min > 0.0 && l.n_min < l.n_max && l.n_max < 1.0))
    throw InputError("porosity_limits",
                     fmt::format("need 0 < n_min < n_max < 1, got n_min = {:.4f}, n_max = {:.4f}",
                                 l.n_min, l.n_max));
}

double relative_density(const PorosityLimits& l, double n) {
  validate(l);
  return (l.n_max - n) * (1.0 - l.n_min) / ((l.n_max - l.n_min) * (1.0 - n));
}

double porosity_for_relative_density(const PorosityLimits& l, double dr) {
  validate(l);
  if (!(dr >= 0.0 && dr <= 1.0))
    throw InputError("target.dr", fmt::format("must be in [0, 1], got {}", dr));
  const double k = dr * (l.n_max - l.n_min);
  const double s = 1.0 - l.n_min;
  return (s * l.n_max - k) / (s - k);
}

}  // namespace drpack
