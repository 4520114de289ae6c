#pragma once
// Touching sphere-sphere contacts gathered into structure-of-arrays form, so that a contact law
// can evaluate a whole batch with SIMD instructions. The pair loop gathers (centre offset, relative
// velocities, spin, spring), the law fills the outputs, the pair loop scatters them.
#include <cstdint>

#include "drpack/physics/contact_geometry.hpp"

namespace drpack {

// Each array starts on its own cache line for the SIMD law, whatever padding that costs.
struct ContactBatch {  // NOLINT(clang-analyzer-optin.performance.Padding)
  static constexpr int capacity = 64;
  int size = 0;

  // Inputs. d = x_j - x_i with d2 = |d|^2 < (r_i + r_j)^2; dv = v_i - v_j.
  alignas(64) double dx[capacity], dy[capacity], dz[capacity], d2[capacity];
  alignas(64) double ri[capacity], rj[capacity];
  alignas(64) double dvx[capacity], dvy[capacity], dvz[capacity];
  alignas(64) double wix[capacity], wiy[capacity], wiz[capacity];
  alignas(64) double wjx[capacity], wjy[capacity], wjz[capacity];
  alignas(64) double sqrt_m_eff[capacity];
  // The tangential spring: read, then overwritten with its updated value.
  alignas(64) double sx[capacity], sy[capacity], sz[capacity];
  // Where each contact came from, for the scatter: particles i < j and the pair's list slot.
  std::uint32_t i[capacity], j[capacity], slot[capacity];

  // Outputs: force on i (j gets the opposite), torques on i and on j, and the deepest overlap
  // beyond limit x min(r_i, r_j) (> 0: too deep).
  alignas(64) double fx[capacity], fy[capacity], fz[capacity];
  alignas(64) double tix[capacity], tiy[capacity], tiz[capacity];
  alignas(64) double tjx[capacity], tjy[capacity], tjz[capacity];
  double worst_excess = 0.0;
};

// Contact c of the batch through a law's scalar evaluate(g, v_rel, sqrt_m_eff, r_eff, spring, dt),
// from the spring it came in with: the outputs, as a batch kernel would write them. Returns the
// overlap.
template <class Law>
double evaluate_in_batch(const Law& law, ContactBatch& b, int c, Vec3 spring, double dt) {
  const ContactGeometry g = sphere_sphere({b.dx[c], b.dy[c], b.dz[c]}, b.d2[c], b.ri[c], b.rj[c]);
  const Vec3 v_rel = contact_relative_velocity(
      g, {b.dvx[c], b.dvy[c], b.dvz[c]}, {b.wix[c], b.wiy[c], b.wiz[c]}, {}, {b.wjx[c], b.wjy[c], b.wjz[c]});
  const double r_eff = b.ri[c] * b.rj[c] / (b.ri[c] + b.rj[c]);
  const ContactResult r = law.evaluate(g, v_rel, b.sqrt_m_eff[c], r_eff, spring, dt);
  const Vec3 n_x_f = cross(g.normal, r.force);
  b.fx[c] = r.force.x, b.fy[c] = r.force.y, b.fz[c] = r.force.z;
  b.tix[c] = n_x_f.x * g.arm_i, b.tiy[c] = n_x_f.y * g.arm_i, b.tiz[c] = n_x_f.z * g.arm_i;
  b.tjx[c] = n_x_f.x * g.arm_j, b.tjy[c] = n_x_f.y * g.arm_j, b.tjz[c] = n_x_f.z * g.arm_j;
  b.sx[c] = spring.x, b.sy[c] = spring.y, b.sz[c] = spring.z;
  return g.overlap;
}

}  // namespace drpack
