#pragma once
// Physical inputs of the linear spring-dashpot contact (paper Table 1) and the closed forms
// derived from them. One parameter set per contact type: particle-particle, particle-wall.
#include <cmath>

namespace drpack {

struct ContactParams {
  double normal_stiffness = 1.0e6;    // k_n, N/m
  double shear_stiffness = 4.0e5;     // k_s, N/m
  double friction = 0.8;              // Coulomb mu
  double normal_damping_ratio = 0.5;  // beta_n: eta_n = 2 beta_n sqrt(m_eff k_n)
  double shear_damping_ratio = 0.5;   // beta_s: eta_s = 2 beta_s sqrt(m_eff k_s)
  bool no_tension = false;            // clamp the total normal force at zero
};

// Restitution of a normal impact when the dashpot may pull (contact lasts while overlapping):
// e = exp(-pi b / sqrt(1 - b^2)).
inline double restitution_from_damping_ratio(double b) {
  return std::exp(-M_PI * b / std::sqrt(1.0 - b * b));
}
// Inverse of the above: b = -ln e / sqrt(pi^2 + ln^2 e).
inline double damping_ratio_from_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}
// Restitution with the no-tension clamp (Schwager & Poeschel 2007): the contact ends when the
// force, not the overlap, returns to zero:
// e = exp(-b/sqrt(1-b^2) (pi - atan(2 b sqrt(1-b^2) / (1 - 2 b^2)))), for b < 1/sqrt(2).
inline double restitution_no_tension(double b) {
  const double s = std::sqrt(1.0 - b * b);
  return std::exp(-b / s * (M_PI - std::atan(2.0 * b * s / (1.0 - 2.0 * b * b))));
}
// Undamped angular frequency w0 = sqrt(k / m_eff).
inline double natural_frequency(double stiffness, double effective_mass) {
  return std::sqrt(stiffness / effective_mass);
}
// Duration of a normal impact while overlapping: pi / (w0 sqrt(1 - b^2)).
inline double contact_duration(double stiffness, double effective_mass, double b) {
  return M_PI / (natural_frequency(stiffness, effective_mass) * std::sqrt(1.0 - b * b));
}
// Stability limit of central differences for a damped linear oscillator:
// dt_crit = 2 (sqrt(1 + b^2) - b) / w0.
inline double critical_time_step(double stiffness, double effective_mass, double b) {
  return 2.0 * (std::sqrt(1.0 + b * b) - b) / natural_frequency(stiffness, effective_mass);
}

}  // namespace drpack
