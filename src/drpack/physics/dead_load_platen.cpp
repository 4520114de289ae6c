#include "drpack/physics/dead_load_platen.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

DeadLoadMotion::DeadLoadMotion(double mass, double gravity_along_normal, double max_speed)
    : mass_(mass), gravity_n_(gravity_along_normal), max_speed_(max_speed) {
  if (!(mass > 0.0)) throw InputError("platen mass", fmt::format("must be positive, got {} kg", mass));
}

void DeadLoadMotion::advance(Wall& wall, double /*t_new*/, double dt) const {
  const double acceleration = dot(wall.force, wall.normal) / mass_ + gravity_n_;
  wall.velocity = std::clamp(wall.velocity + acceleration * dt, -max_speed_, max_speed_);
  wall.offset += wall.velocity * dt;
}

}  // namespace drpack
