#pragma once
// Hertz-Mindlin, as LIGGGHTS (`model hertz tangential history`) and LAMMPS (hertz/material with
// mindlin) define it, for users who want the nonlinear law beside the paper's linear one:
//   normal   F_n = 4/3 E* sqrt(R*) delta^(3/2) + eta_n v_n,   S_n = 2 E* sqrt(R* delta)
//   shear    F_t = -(S_t xi + eta_t v_t), capped at mu |F_n|,  S_t = 8 G* sqrt(R* delta)
//   dashpots eta = 2 sqrt(5/6) beta sqrt(S m*),  beta = -ln e / sqrt(ln^2 e + pi^2)
// xi is the tangential displacement kept for the contact (the spring), as for the linear law;
// R* = r_i r_j / (r_i + r_j) for two spheres and r for a sphere on a wall.
#include <cmath>

#include "drpack/core/vec3.hpp"
#include "drpack/physics/contact_batch.hpp"
#include "drpack/physics/contact_geometry.hpp"
#include "drpack/physics/contact_params.hpp"
#include "drpack/physics/linear_spring_dashpot.hpp"

namespace drpack {

// beta = -ln e / sqrt(ln^2 e + pi^2): the linear law's damping ratio for restitution e, which the
// Hertzian dashpot takes over. It gives the Hertzian contact a restitution independent of the
// impact speed and within 1e-3 of e for e = 0.1-0.95 (verification/test_hertz_mindlin).
inline double hertz_damping_beta(double restitution) { return damping_ratio_from_restitution(restitution); }

class HertzMindlin {
 public:
  explicit HertzMindlin(const ContactParams& p)
      : params_(p), damping_factor_(2.0 * std::sqrt(5.0 / 6.0) * hertz_damping_beta(p.restitution)) {}

  const ContactParams& params() const { return params_; }

  // As LinearSpringDashpot::evaluate, with the contact's effective radius R*.
  ContactResult evaluate(const ContactGeometry& g, const Vec3& v_rel, double sqrt_m_eff, double r_eff,
                         Vec3& spring, double dt) const {
    const Vec3& n = g.normal;
    const double a = std::sqrt(r_eff * g.overlap);  // the contact radius
    const double s_n = 2.0 * params_.effective_youngs_modulus * a;
    const double s_t = 8.0 * params_.effective_shear_modulus * a;
    const double v_n = dot(v_rel, n);  // > 0 approaching
    const double eta_n = damping_factor_ * std::sqrt(s_n) * sqrt_m_eff;
    double f_n = 2.0 / 3.0 * s_n * g.overlap + eta_n * v_n;
    const bool clamped = params_.no_tension && f_n < 0.0;
    if (clamped) f_n = 0.0;
    const Vec3 v_t = v_rel - n * v_n;
    turn_into_tangent_plane(spring, n);
    spring += v_t * dt;
    const double eta_t = damping_factor_ * std::sqrt(s_t) * sqrt_m_eff;
    Vec3 f_s = -(spring * s_t + v_t * eta_t);
    const bool slides =
        s_t > 0.0 && cap_by_friction(f_s, spring, v_t, eta_t, s_t, params_.friction * std::fabs(f_n));
    return {f_s - n * f_n, f_n, clamped ? 0.0 : eta_n, slides ? 0.0 : eta_t};
  }

  // The batch, contact by contact through the scalar law (no SIMD kernel: the option's speed is
  // secondary to the paper's law).
  void evaluate(ContactBatch& b, double dt, double overlap_limit) const;

  // The undamped normal force and the elastic energy it stores: 4/3 E* sqrt(R*) delta^(3/2) and
  // 8/15 E* sqrt(R*) delta^(5/2).
  double elastic_force(double overlap, double r_eff) const {
    return 4.0 / 3.0 * params_.effective_youngs_modulus * std::sqrt(r_eff) * std::pow(overlap, 1.5);
  }
  double elastic_energy(double overlap, double r_eff) const {
    return 8.0 / 15.0 * params_.effective_youngs_modulus * std::sqrt(r_eff) * std::pow(overlap, 2.5);
  }

  // dF/d delta of the elastic normal force: S_n = 2 E* sqrt(R* delta).
  double normal_stiffness(double overlap, double r_eff) const {
    return 2.0 * params_.effective_youngs_modulus * std::sqrt(r_eff * overlap);
  }
  double normal_damping(double overlap, double sqrt_m_eff, double r_eff) const {
    return damping_factor_ * std::sqrt(2.0 * params_.effective_youngs_modulus * std::sqrt(r_eff * overlap)) *
           sqrt_m_eff;
  }

 private:
  ContactParams params_;
  double damping_factor_;  // 2 sqrt(5/6) beta; times sqrt(S m*) gives a dashpot
};

}  // namespace drpack
