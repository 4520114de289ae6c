#pragma once
// A platen that holds a set normal stress (MercuryDPM's stress-controlled boundary, PFC's servo).
// Its velocity along its normal follows the stress error, v = G (sigma_target - sigma), with the
// gain chosen as in PFC so that, were the contacts on the platen its only compliance, one step
// would remove the fraction `relaxation` of the error. A change of platen velocity changes the
// contact force at once through the dashpots as well as through the springs, so both count:
//   G = relaxation A / (N_c (k_n dt + eta_n)),  eta_n = 2 beta_n sqrt(m k_n), m a typical particle.
// (With Table 1, eta_n / (k_n dt) is about 2: a spring-only gain would overshoot every step.)
// The bed behind the contacts is softer than this, so the real response is slower and does not
// overshoot. The speed is capped (a controller must not outrun the neighbour skin).
#include <functional>

#include "drpack/physics/wall.hpp"

namespace drpack {

struct ServoSettings {
  double target_stress = 14.0e3;  // Pa, compression positive
  double relaxation = 0.5;        // fraction of the error removed per step (0, 1]
  double max_speed = 0.1;         // m/s; also used to approach when nothing touches
  double contact_mass = 0.0;      // kg, a typical particle mass (for eta_n); 0: springs only
};

class ServoPlatenMotion final : public WallMotion {
 public:
  // feed_forward(t): a velocity along the normal added to the controller's (m/s): on a
  // vibration table the platen rides with the shaking frame and the servo only corrects the
  // stress; a controller alone cannot follow 60 Hz and squeezes the bed every cycle.
  explicit ServoPlatenMotion(const ServoSettings& s, std::function<double(double)> feed_forward = {})
      : settings_(s), feed_forward_(std::move(feed_forward)) {}
  void advance(Wall& wall, double t_new, double dt) const override;
  const ServoSettings& settings() const { return settings_; }
  // The velocity the controller asks for, given the wall's last measured state.
  double commanded_velocity(const Wall& wall, double dt) const;

 private:
  ServoSettings settings_;
  std::function<double(double)> feed_forward_;
};

}  // namespace drpack
