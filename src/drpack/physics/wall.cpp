#include "drpack/physics/wall.hpp"

#include <cmath>

namespace drpack {

void ConstantVelocityMotion::advance(Wall& wall, double /*t_new*/, double dt) const {
  wall.velocity = velocity_;
  wall.offset += velocity_ * dt;
}

SinusoidalMotion::SinusoidalMotion(double base_offset, double amplitude, double frequency, double start_time)
    : base_(base_offset), amplitude_(amplitude), omega_(2.0 * M_PI * frequency), t0_(start_time) {}

void SinusoidalMotion::advance(Wall& wall, double t_new, double /*dt*/) const {
  const double phase = omega_ * (t_new - t0_);
  wall.offset = base_ + amplitude_ * std::sin(phase);
  wall.velocity = amplitude_ * omega_ * std::cos(phase);
}

}  // namespace drpack
