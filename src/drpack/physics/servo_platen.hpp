#pragma once
// A platen that holds a set normal stress (MercuryDPM's stress-controlled boundary, PFC's servo).
// Its velocity along its normal follows the stress error, v = G (sigma_target - sigma), with the
// gain chosen as in PFC so that, were the contacts on the platen its only compliance, one step
// would remove the fraction `relaxation` of the error. A change of platen velocity changes the
// contact force at once through the dashpots as well as through the springs, so both count,
// contact by contact (Wall::velocity_response):
//   G = relaxation A / sum_c (k_n,c dt + eta_n,c),  eta_n,c = 2 beta_n sqrt(m_c k_n) (linear law).
// (With Table 1, eta_n / (k_n dt) is about 2: a spring-only gain would overshoot every step.)
// The dashpots go with the grains actually under the platen: on a wide grading (Cu 3.1) these
// weigh up to 500 times the smallest, and a gain from the mean mass overshot every step, the
// stress alternating in sign. The bed behind the contacts is softer than the contacts, so the
// real response is slower and does not overshoot; on that wide grading it is slow: the heavy
// grains' dashpots resist only until those grains follow the platen, and the stress climbs to
// the target slowly (both measured: docs/RESULTS.md, "The paper's section 3.5: the method on
// gradings A, B and C", its paragraph on C's servo). The speed is capped (a controller must not
// outrun the neighbour skin).
#include <functional>

#include "drpack/physics/wall.hpp"

namespace drpack {

struct ServoSettings {
  double target_stress = 14.0e3;  // Pa, compression positive
  double relaxation = 0.5;        // fraction of the error removed per step (0, 1]
  double max_speed = 0.1;         // m/s; also used to approach when nothing touches
};

class ServoPlatenMotion final : public WallMotion {
 public:
  // feed_forward(t): a velocity along the normal added to the controller's (m/s): on a
  // vibration table the platen rides with the shaking frame and the servo only corrects the
  // stress; a controller alone cannot follow 60 Hz and squeezes the bed every cycle.
  explicit ServoPlatenMotion(const ServoSettings& s, std::function<double(double)> feed_forward = {})
      : settings_(s), feed_forward_(std::move(feed_forward)) {}
  void advance(Wall& wall, double t_new, double dt) const override;
  double held_load(const Wall& wall) const override { return settings_.target_stress * wall.area; }
  const ServoSettings& settings() const { return settings_; }
  // The velocity the controller asks for, given the wall's last measured state.
  double commanded_velocity(const Wall& wall) const;

 private:
  ServoSettings settings_;
  std::function<double(double)> feed_forward_;
};

}  // namespace drpack
