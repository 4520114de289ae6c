#include "drpack/physics/time_step.hpp"

#include <algorithm>
#include <cmath>

namespace drpack {

namespace {

// The linear stiffnesses and damping ratios a contact acts with.
ContactParams linearised(const ContactParams& p, double r_eff) {
  if (p.model != ContactModel::hertz_mindlin) return p;
  ContactParams l = p;
  const double a = r_eff * std::sqrt(hertz_reference_overlap);  // sqrt(R* delta_ref)
  l.normal_stiffness = 2.0 * p.effective_youngs_modulus * a;
  l.shear_stiffness = 8.0 * p.effective_shear_modulus * a;
  l.normal_damping_ratio = l.shear_damping_ratio =
      std::sqrt(5.0 / 6.0) * damping_ratio_from_restitution(p.restitution);
  return l;
}

}  // namespace

double contact_critical_time_step(const ContactParams& params, double effective_mass, double r_eff,
                                  DashpotTiming timing) {
  ContactParams p = linearised(params, r_eff);
  if (timing == DashpotTiming::centred) p.normal_damping_ratio = p.shear_damping_ratio = 0.0;
  const double normal = critical_time_step(p.normal_stiffness, effective_mass, p.normal_damping_ratio);
  const double tangential_mass = 2.0 / 7.0 * effective_mass;
  const double b_t = p.shear_damping_ratio * std::sqrt(effective_mass / tangential_mass);
  const double tangential = critical_time_step(p.shear_stiffness, tangential_mass, b_t);
  return std::min(normal, tangential);
}

double default_time_step_safety(DashpotTiming wall_dashpot) {
  return wall_dashpot == DashpotTiming::centred ? 0.8 : 0.5;
}

}  // namespace drpack
