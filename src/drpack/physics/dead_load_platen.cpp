#include "drpack/physics/dead_load_platen.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

DeadLoadMotion::DeadLoadMotion(double mass, double gravity_along_normal, double max_speed,
                               std::function<double(double)> feed_forward, double damping_rate)
    : mass_(mass),
      gravity_n_(gravity_along_normal),
      max_speed_(max_speed),
      feed_forward_(std::move(feed_forward)),
      damping_rate_(damping_rate) {
  if (!(mass > 0.0)) throw InputError("platen mass", fmt::format("must be positive, got {} kg", mass));
}

void DeadLoadMotion::advance(Wall& wall, double t_new, double dt) const {
  const double relative = wall.velocity - feed_forward(t_new - dt);  // u, the body's own
  const double acceleration = dot(wall.force, wall.normal) / mass_ + gravity_n_ - damping_rate_ * relative;
  wall.velocity = feed_forward(t_new) + std::clamp(relative + acceleration * dt, -max_speed_, max_speed_);
  wall.offset += wall.velocity * dt;
}

}  // namespace drpack
