#pragma once
// Rolling resistance, the elastic-plastic spring-dashpot model (EPSD; Ai, Chen, Rotter and Ooi 2011,
// model type C), beside either contact law: a spring on the relative rotation of the two bodies
// about the contact, capped at full mobilisation, and a dashpot that acts while it is below the cap.
//   k_r = 2.25 k_n mu_r^2 R*^2           (k_n: the contact's normal stiffness, Hertz's tangent one)
//   M_k += -k_r (w_i - w_j)_t dt,  |M_k| <= mu_r R* |F_n|
//   M_d = -eta_r 2 sqrt(I_r k_r) (w_i - w_j)_t below the cap, 0 at it
//   I_r = 1 / (1 / (I_i + m_i r_i^2) + 1 / (I_j + m_j r_j^2))   (on a wall: I_i + m_i r_i^2)
// The moment acts on i and its opposite on j: a couple, so angular momentum is kept.
#include <cmath>

#include "drpack/core/vec3.hpp"
#include "drpack/physics/contact_params.hpp"
#include "drpack/physics/tangent_plane.hpp"

namespace drpack {

struct RollingContact {
  Vec3 normal;              // unit, from i to j
  Vec3 relative_spin;       // w_i - w_j
  double normal_force;      // F_n, N
  double normal_stiffness;  // k_n, N/m
  double r_eff;             // R*, m
  double rolling_inertia;   // I_r, kg m2
};

class RollingResistance {
 public:
  explicit RollingResistance(const ContactParams& p)
      : friction_(p.rolling_friction), damping_(p.rolling_damping) {}
  bool active() const { return friction_ > 0.0; }

  // The moment on i; `moment` is the spring moment M_k kept for the contact, updated.
  Vec3 evaluate(const RollingContact& c, Vec3& moment, double dt) const {
    const Vec3& n = c.normal;
    const Vec3 w_r = c.relative_spin - n * dot(c.relative_spin, n);  // rolling, not twisting
    const double k_r = 2.25 * c.normal_stiffness * friction_ * friction_ * c.r_eff * c.r_eff;
    turn_into_tangent_plane(moment, n);
    moment -= w_r * (k_r * dt);
    const double cap = friction_ * c.r_eff * std::fabs(c.normal_force);
    const double m2 = norm2(moment);
    if (m2 > cap * cap) {
      moment *= cap / std::sqrt(m2);
      return moment;  // fully mobilised: no dashpot
    }
    return moment - w_r * (damping_ * 2.0 * std::sqrt(c.rolling_inertia * k_r));
  }

 private:
  double friction_, damping_;
};

// I + m r^2 of a solid sphere about a point of its surface: 7/5 m r^2.
inline double rolling_inertia_about_contact(double mass, double radius) {
  return 1.4 * mass * radius * radius;
}

}  // namespace drpack
