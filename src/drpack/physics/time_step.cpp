#include "drpack/physics/time_step.hpp"

#include <algorithm>
#include <cmath>

namespace drpack {

double contact_critical_time_step(const ContactParams& p, double effective_mass) {
  const double normal = critical_time_step(p.normal_stiffness, effective_mass, p.normal_damping_ratio);
  const double tangential_mass = 2.0 / 7.0 * effective_mass;
  const double b_t = p.shear_damping_ratio * std::sqrt(effective_mass / tangential_mass);
  const double tangential = critical_time_step(p.shear_stiffness, tangential_mass, b_t);
  return std::min(normal, tangential);
}

double critical_time_step(const TimeStepInputs& in) {
  double dt = contact_critical_time_step(in.particle_particle, 0.5 * in.min_mass);
  if (in.has_walls) dt = std::min(dt, contact_critical_time_step(in.particle_wall, in.min_mass));
  return dt;
}

}  // namespace drpack
