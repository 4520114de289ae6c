#include "drpack/physics/servo_platen.hpp"

#include <algorithm>

namespace drpack {

double ServoPlatenMotion::commanded_velocity(const Wall& wall, double dt) const {
  const double cap = settings_.max_speed;
  if (wall.contacts == 0) return cap;  // nothing to push on yet: approach the bed
  const double gain = settings_.relaxation * wall.area /
                      (wall.law.params().normal_stiffness * wall.contacts * dt);
  const double v = gain * (settings_.target_stress - wall.normal_stress());
  return std::clamp(v, -cap, cap);
}

void ServoPlatenMotion::advance(Wall& wall, double /*t_new*/, double dt) const {
  wall.velocity = commanded_velocity(wall, dt);
  wall.offset += wall.velocity * dt;
}

}  // namespace drpack
