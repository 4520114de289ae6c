#include "drpack/engine/lammps_law.hpp"

#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

double tsuji_alpha(double e) {
  // LAMMPS pair granular, damping tsuji: alpha(e) as a polynomial in the restitution input.
  constexpr double c[] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double a = 0.0;
  for (int k = 6; k >= 0; --k) a = a * e + c[k];
  return a;
}

double tsuji_restitution_for_damping_ratio(double beta, const char* field) {
  const double alpha = 2.0 * beta;
  if (!(alpha >= 0.0 && alpha <= tsuji_alpha(0.0)))
    throw InputError(field, fmt::format("LAMMPS's Tsuji damping gives damping ratios in [0, {:.4f}], not {}",
                                        0.5 * tsuji_alpha(0.0), beta));
  // alpha(1) is 0.0003, not 0 (the polynomial's rounded coefficients): an undamped law gets e = 1,
  // a damping ratio of 0.00015.
  if (alpha <= tsuji_alpha(1.0)) return 1.0;
  double lo = 0.0, hi = 1.0;  // alpha falls monotonically over [0, 1]
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_alpha(mid) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string lammps_granular_law(const ContactParams& p, const char* field) {
  const double e = tsuji_restitution_for_damping_ratio(p.normal_damping_ratio, field);
  if (p.normal_damping_ratio == 0.0 && p.shear_damping_ratio != 0.0)
    throw InputError(field, "LAMMPS scales the tangential damping by the normal one, which is zero here");
  const double x_t = p.normal_damping_ratio == 0.0
                         ? 0.0
                         : p.shear_damping_ratio * std::sqrt(p.shear_stiffness) /
                               (p.normal_damping_ratio * std::sqrt(p.normal_stiffness));
  return fmt::format(
      "granular hooke {:.9g} {:.9g} tangential linear_history {:.9g} {:.9g} {:.9g} damping tsuji{}",
      p.normal_stiffness, e, p.shear_stiffness, x_t, p.friction, p.no_tension ? " limit_damping" : "");
}

std::string lammps_pair_coeff(const ContactParams& p, const char* field) {
  return lammps_granular_law(p, field).substr(std::string("granular ").size());
}

}  // namespace drpack
