#pragma once
// Touching sphere-sphere contacts gathered into structure-of-arrays form, so that a contact law
// can evaluate a whole batch with SIMD instructions. The pair loop gathers (centre offset, relative
// velocities, spin, spring), the law fills the outputs, the pair loop scatters them.
#include <cstdint>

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

}  // namespace drpack
