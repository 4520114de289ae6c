#pragma once
// Relative density, paper eq. (9):
//   Dr = (n_max - n)(1 - n_min) / ((n_max - n_min)(1 - n)),
// and its inverse n(Dr) = ((1 - n_min) n_max - Dr (n_max - n_min)) / ((1 - n_min) - Dr (n_max - n_min)).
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

// Dry density rho_d = (1 - n) rho_s.
inline double dry_density(double porosity, double particle_density) {
  return (1.0 - porosity) * particle_density;
}

}  // namespace drpack
