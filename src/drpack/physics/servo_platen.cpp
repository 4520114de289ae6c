#include "drpack/physics/servo_platen.hpp"

#include <algorithm>
#include <cmath>

namespace drpack {

double ServoPlatenMotion::commanded_velocity(const Wall& wall, double dt) const {
  const double cap = settings_.max_speed;
  if (wall.contacts == 0) return cap;  // nothing to push on yet: approach the bed
  const ContactParams& p = wall.law.params();
  const double eta = 2.0 * p.normal_damping_ratio * std::sqrt(settings_.contact_mass * p.normal_stiffness);
  const double gain = settings_.relaxation * wall.area / (wall.contacts * (p.normal_stiffness * dt + eta));
  const double v = gain * (settings_.target_stress - wall.normal_stress());
  return std::clamp(v, -cap, cap);
}

void ServoPlatenMotion::advance(Wall& wall, double t_new, double dt) const {
  wall.velocity = commanded_velocity(wall, dt) + (feed_forward_ ? feed_forward_(t_new) : 0.0);
  wall.offset += wall.velocity * dt;
}

}  // namespace drpack
