#pragma once
// Relative density, paper eq. (9):
//   Dr = (n_max - n)(1 - n_min) / ((n_max - n_min)(1 - n)),
// and its inverse n(Dr) = ((1 - n_min) n_max - Dr (n_max - n_min)) / ((1 - n_min) - Dr (n_max - n_min)).
#include "drpack/analysis/porosity.hpp"

namespace drpack {

struct PorosityLimits {
  double n_max = 0.0;  // loosest (deposited)
  double n_min = 0.0;  // densest (QVC with mu_c = 0)
};

// Throws InputError when the limits are not 0 < n_min < n_max < 1.
void validate(const PorosityLimits& limits);
double relative_density(const PorosityLimits& limits, double porosity);
// Throws InputError("target.dr") for Dr outside [0, 1].
double porosity_for_relative_density(const PorosityLimits& limits, double dr);

struct DrEstimate {
  double value = 0.0;
  double standard_error = 0.0;
};

// Covariances of the three porosity estimates where they were measured on the same grains (the
// states of one loose bed); zero treats them as independent.
struct PorosityCovariances {
  double max_min = 0.0, max_n = 0.0, min_n = 0.0;
};

// Eq. (9) with its standard error to first order (the gradient of Dr in n_max, n_min and n
// against their covariance matrix).
DrEstimate relative_density(const PorosityEstimate& n_max, const PorosityEstimate& n_min,
                            const PorosityEstimate& n, const PorosityCovariances& cov = {});

// Dry density rho_d = (1 - n) rho_s.
inline double dry_density(double porosity, double particle_density) {
  return (1.0 - porosity) * particle_density;
}

}  // namespace drpack
