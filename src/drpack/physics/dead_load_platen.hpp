#pragma once
// A platen that is a free body: a surcharge of mass M = sigma A / g resting on the bed under
// gravity, as on a real vibration table (ASTM D4253 puts 13.8 kPa on the specimen; the paper's
// 14 kPa). Newton's law along the wall normal, m dv/dt = (particle force) . n + M g . n, one
// semi-implicit Euler step per time step from the last force evaluation. Unlike a servo it
// follows a shaking bed at once: its inertia, not a gain, sets how it answers, and its time-mean
// stress is the weight over the area. The speed is capped like the servo's (neighbour skin).
//
// Riding a vibration table (feed_forward, the table's velocity along the normal): the same free
// body in the table's frame, wall velocity = feed_forward(t) + u with M du/dt = F . n + M g . n.
// The lab's dead weight (M g = sigma A) is thrown off a bed shaken at 9.3 g; riding with the
// frame it is not, and the bed still sets how it moves. In a periodic state u returns to itself
// over each cycle, so the cycle-mean contact force is exactly M g: the surcharge holds the set
// stress on average over every cycle, whatever the swing within it (momentum balance, with no
// gain to tune). u is not a state of its own: it is the wall's velocity less feed_forward.
// damping_rate (1/s) adds a dashpot on u alone, M du/dt = ... - M damping_rate u, which damps the
// body's bouncing on the bed and leaves its mean force M g while the bed's settling is slow.
#include <functional>

#include "drpack/physics/wall.hpp"

namespace drpack {

class DeadLoadMotion final : public WallMotion {
 public:
  // mass: kg; gravity_along_normal: g . n (> 0 when gravity pushes the wall into the domain).
  DeadLoadMotion(double mass, double gravity_along_normal, double max_speed,
                 std::function<double(double)> feed_forward = {}, double damping_rate = 0.0);
  void advance(Wall& wall, double t_new, double dt) const override;
  double held_load(const Wall&) const override { return mass_ * gravity_n_; }

 private:
  double feed_forward(double t) const { return feed_forward_ ? feed_forward_(t) : 0.0; }
  double mass_, gravity_n_, max_speed_;
  std::function<double(double)> feed_forward_;
  double damping_rate_;
};

}  // namespace drpack
