#include "drpack/physics/linear_spring_dashpot.hpp"

#include <algorithm>
#include <cmath>

namespace drpack {

namespace {

// Branches of the scalar law become selects so the loop vectorises. Compiled twice, for the
// baseline ISA and for AVX2, and picked once by what the CPU has; without FP contraction (set in
// CMake) both round alike.
struct BatchConstants {
  double kn, ks, mu, cn, cs, inv_ks;
  bool no_tension;
};

[[gnu::always_inline]] inline void evaluate_batch(const BatchConstants& k, ContactBatch& b, double dt,
                                                  double overlap_limit, double* turn_exactly, double* in_x,
                                                  double* in_y, double* in_z, double& exact_turns) {
  const double kn = k.kn, ks = k.ks, mu = k.mu, cn = k.cn, cs = k.cs, inv_ks = k.inv_ks;
  const bool no_tension = k.no_tension;
  double worst = b.worst_excess;
  double turns = 0.0;
  const int n = b.size;
#pragma omp simd reduction(max : worst) reduction(+ : turns)
  for (int c = 0; c < n; ++c) {
    // Geometry (sphere_sphere) and the contact-point velocity.
    const double dist = std::sqrt(b.d2[c]);
    const double inv = 1.0 / dist;
    const double nx = b.dx[c] * inv, ny = b.dy[c] * inv, nz = b.dz[c] * inv;
    const double overlap = b.ri[c] + b.rj[c] - dist;
    const double arm_i = b.ri[c] - 0.5 * overlap, arm_j = b.rj[c] - 0.5 * overlap;
    worst = std::max(worst, overlap - overlap_limit * std::min(b.ri[c], b.rj[c]));
    const double ax = b.wix[c] * arm_i + b.wjx[c] * arm_j;
    const double ay = b.wiy[c] * arm_i + b.wjy[c] * arm_j;
    const double az = b.wiz[c] * arm_i + b.wjz[c] * arm_j;
    const double vx = b.dvx[c] + (ay * nz - az * ny);
    const double vy = b.dvy[c] + (az * nx - ax * nz);
    const double vz = b.dvz[c] + (ax * ny - ay * nx);
    // Normal force.
    const double v_n = vx * nx + vy * ny + vz * nz;
    double f_n = kn * overlap + cn * b.sqrt_m_eff[c] * v_n;
    if (no_tension) f_n = f_n < 0.0 ? 0.0 : f_n;
    const double vtx = vx - nx * v_n, vty = vy - ny * v_n, vtz = vz - nz * v_n;
    // Spring kept in the tangent plane with its length (series form; the exact form is left to
    // the scalar path for the contacts that need it).
    double sx = b.sx[c], sy = b.sy[c], sz = b.sz[c];
    in_x[c] = sx, in_y[c] = sy, in_z[c] = sz;
    const double s2 = sx * sx + sy * sy + sz * sz;
    const double sn = sx * nx + sy * ny + sz * nz;
    const bool has_spring = s2 > 0.0;
    const double q = sn * sn / (has_spring ? s2 : 1.0);
    const bool exact = has_spring && q >= 1e-4;
    turn_exactly[c] = exact ? 1.0 : 0.0;
    turns += turn_exactly[c];
    const double scale = 1.0 + q * (0.5 + 0.375 * q);
    sx = has_spring ? (sx - nx * sn) * scale : sx;
    sy = has_spring ? (sy - ny * sn) * scale : sy;
    sz = has_spring ? (sz - nz * sn) * scale : sz;
    sx += vtx * dt, sy += vty * dt, sz += vtz * dt;
    // Shear force with the Coulomb cap.
    const double eta_s = cs * b.sqrt_m_eff[c];
    double fsx = -(sx * ks + vtx * eta_s), fsy = -(sy * ks + vty * eta_s), fsz = -(sz * ks + vtz * eta_s);
    const double limit = mu * std::fabs(f_n);
    const double fs2 = fsx * fsx + fsy * fsy + fsz * fsz;
    const bool slides = fs2 > limit * limit;
    const double ratio = limit / std::sqrt(slides ? fs2 : 1.0);
    fsx = slides ? fsx * ratio : fsx, fsy = slides ? fsy * ratio : fsy, fsz = slides ? fsz * ratio : fsz;
    sx = slides ? -(fsx + vtx * eta_s) * inv_ks : sx;
    sy = slides ? -(fsy + vty * eta_s) * inv_ks : sy;
    sz = slides ? -(fsz + vtz * eta_s) * inv_ks : sz;
    // Force on i and the torques.
    const double fx = fsx - nx * f_n, fy = fsy - ny * f_n, fz = fsz - nz * f_n;
    const double ux = ny * fz - nz * fy, uy = nz * fx - nx * fz, uz = nx * fy - ny * fx;
    b.fx[c] = fx, b.fy[c] = fy, b.fz[c] = fz;
    b.tix[c] = ux * arm_i, b.tiy[c] = uy * arm_i, b.tiz[c] = uz * arm_i;
    b.tjx[c] = ux * arm_j, b.tjy[c] = uy * arm_j, b.tjz[c] = uz * arm_j;
    b.sx[c] = sx, b.sy[c] = sy, b.sz[c] = sz;
  }
  b.worst_excess = worst;
  exact_turns = turns;
}

using BatchKernel = void (*)(const BatchConstants&, ContactBatch&, double, double, double*, double*, double*,
                             double*, double&);

void evaluate_batch_baseline(const BatchConstants& k, ContactBatch& b, double dt, double limit, double* turn,
                             double* x, double* y, double* z, double& turns) {
  evaluate_batch(k, b, dt, limit, turn, x, y, z, turns);
}

#if defined(__x86_64__)
[[gnu::target("avx2")]] void evaluate_batch_avx2(const BatchConstants& k, ContactBatch& b, double dt,
                                                 double limit, double* turn, double* x, double* y, double* z,
                                                 double& turns) {
  evaluate_batch(k, b, dt, limit, turn, x, y, z, turns);
}

// 8 contacts per instruction; GCC keeps to 256-bit vectors for AVX-512 unless told otherwise.
[[gnu::target("avx512f,avx512dq,avx512vl,prefer-vector-width=512")]] void evaluate_batch_avx512(
    const BatchConstants& k, ContactBatch& b, double dt, double limit, double* turn, double* x, double* y,
    double* z, double& turns) {
  evaluate_batch(k, b, dt, limit, turn, x, y, z, turns);
}
#endif

BatchKernel pick_batch_kernel() {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl"))
    return evaluate_batch_avx512;
  if (__builtin_cpu_supports("avx2")) return evaluate_batch_avx2;
#endif
  return evaluate_batch_baseline;
}

}  // namespace

void LinearSpringDashpot::evaluate(ContactBatch& b, double dt, double overlap_limit) const {
  static const BatchKernel kernel = pick_batch_kernel();
  const BatchConstants k{params_.normal_stiffness, params_.shear_stiffness, params_.friction,
                         normal_damping_factor_,   shear_damping_factor_,   1.0 / params_.shear_stiffness,
                         params_.no_tension};
  // The exact path needs the spring as it came in.
  alignas(64) double turn_exactly[ContactBatch::capacity];
  alignas(64) double in_x[ContactBatch::capacity], in_y[ContactBatch::capacity], in_z[ContactBatch::capacity];
  double exact_turns = 0.0;
  kernel(k, b, dt, overlap_limit, turn_exactly, in_x, in_y, in_z, exact_turns);
  if (exact_turns == 0.0) return;
  for (int c = 0; c < b.size; ++c)
    if (turn_exactly[c] != 0.0) evaluate_in_batch(*this, b, c, {in_x[c], in_y[c], in_z[c]}, dt);
}

}  // namespace drpack
