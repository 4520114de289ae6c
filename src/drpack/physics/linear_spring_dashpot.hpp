#pragma once
// The paper's eqs (3)-(4): linear spring-dashpot in the normal and tangential directions with a
// Coulomb cap. A value type: derived constants are computed once from ContactParams; evaluate()
// knows nothing of neighbour lists or storage.
#include <cmath>

#include "drpack/core/vec3.hpp"
#include "drpack/physics/contact_batch.hpp"
#include "drpack/physics/contact_geometry.hpp"
#include "drpack/physics/contact_params.hpp"
#include "drpack/physics/tangent_plane.hpp"

namespace drpack {

class LinearSpringDashpot {
 public:
  LinearSpringDashpot() : LinearSpringDashpot(ContactParams{}) {}
  explicit LinearSpringDashpot(const ContactParams& p)
      : params_(p),
        normal_damping_factor_(2.0 * p.normal_damping_ratio * std::sqrt(p.normal_stiffness)),
        shear_damping_factor_(2.0 * p.shear_damping_ratio * std::sqrt(p.shear_stiffness)) {}

  const ContactParams& params() const { return params_; }

  // spring: the tangential displacement delta_s kept for this contact, updated in place.
  // v_rel: velocity of i's contact point relative to j's. m_eff: m_i m_j/(m_i+m_j), or m_i.
  // The same with the effective radius, which the linear law does not use (for a uniform call).
  ContactResult evaluate(const ContactGeometry& g, const Vec3& v_rel, double sqrt_m_eff, double /*r_eff*/,
                         Vec3& spring, double dt) const {
    return evaluate(g, v_rel, sqrt_m_eff, spring, dt);
  }
  ContactResult evaluate(const ContactGeometry& g, const Vec3& v_rel, double sqrt_m_eff, Vec3& spring,
                         double dt) const {
    const Vec3& n = g.normal;
    const double v_n = dot(v_rel, n);  // > 0 approaching
    const double eta_n = normal_damping_factor_ * sqrt_m_eff;
    double f_n = params_.normal_stiffness * g.overlap + eta_n * v_n;
    const bool clamped = params_.no_tension && f_n < 0.0;
    if (clamped) f_n = 0.0;
    const Vec3 v_t = v_rel - n * v_n;

    turn_into_tangent_plane(spring, n);
    spring += v_t * dt;
    const double eta_s = shear_damping_factor_ * sqrt_m_eff;
    Vec3 f_s = -(spring * params_.shear_stiffness + v_t * eta_s);
    const bool slides =
        cap_by_friction(f_s, spring, v_t, eta_s, params_.shear_stiffness, params_.friction * std::fabs(f_n));
    return {f_s - n * f_n, f_n, clamped ? 0.0 : eta_n, slides ? 0.0 : eta_s};
  }

  // The same law over a batch of touching sphere-sphere contacts, geometry included, with the
  // same operations in the same order: bitwise the results of sphere_sphere, relative velocity
  // and evaluate() above (tested), but SIMD over contacts. Also tracks the deepest overlap beyond
  // overlap_limit x the smaller radius in b.worst_excess.
  void evaluate(ContactBatch& b, double dt, double overlap_limit) const;

  // The normal spring's stiffness, N/m (the same at every overlap).
  double normal_stiffness(double /*overlap*/, double /*r_eff*/) const { return params_.normal_stiffness; }
  // The normal dashpot eta_n = 2 beta_n sqrt(k_n m*), N s/m (the same at every overlap).
  double normal_damping(double /*overlap*/, double sqrt_m_eff, double /*r_eff*/) const {
    return normal_damping_factor_ * sqrt_m_eff;
  }

 private:
  ContactParams params_;
  double normal_damping_factor_;  // 2 beta_n sqrt(k_n); times sqrt(m_eff) gives eta_n
  double shear_damping_factor_;
};

}  // namespace drpack
