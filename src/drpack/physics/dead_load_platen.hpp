#pragma once
// A platen that is a free body: a surcharge of mass M = sigma A / g resting on the bed under
// gravity, as on a real vibration table (ASTM D4253 puts 13.8 kPa on the specimen; the paper's
// 14 kPa). Newton's law along the wall normal, m dv/dt = (particle force) . n + M g . n, one
// semi-implicit Euler step per time step from the last force evaluation. Unlike a servo it
// follows a shaking bed at once: its inertia, not a gain, sets how it answers, and its time-mean
// stress is the weight over the area. The speed is capped like the servo's (neighbour skin).
#include "drpack/physics/wall.hpp"

namespace drpack {

class DeadLoadMotion final : public WallMotion {
 public:
  // mass: kg; gravity_along_normal: g . n (> 0 when gravity pushes the wall into the domain).
  DeadLoadMotion(double mass, double gravity_along_normal, double max_speed);
  void advance(Wall& wall, double t_new, double dt) const override;

 private:
  double mass_, gravity_n_, max_speed_;
};

}  // namespace drpack
