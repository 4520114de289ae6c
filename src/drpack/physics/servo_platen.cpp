#include "drpack/physics/servo_platen.hpp"

#include <algorithm>
#include <cmath>

namespace drpack {

double ServoPlatenMotion::commanded_velocity(const Wall& wall) const {
  const double cap = settings_.max_speed;
  if (wall.contacts == 0 || wall.velocity_response <= 0.0) return cap;  // nothing to push on yet: approach
  const double gain = settings_.relaxation * wall.area / wall.velocity_response;
  const double v = gain * (settings_.target_stress - wall.normal_stress());
  return std::clamp(v, -cap, cap);
}

void ServoPlatenMotion::advance(Wall& wall, double t_new, double dt) const {
  wall.velocity = commanded_velocity(wall) + (feed_forward_ ? feed_forward_(t_new) : 0.0);
  wall.offset += wall.velocity * dt;
}

}  // namespace drpack
