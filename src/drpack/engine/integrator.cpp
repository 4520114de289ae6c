// Velocity Verlet: the first half kick and the drift (the second half kick is fused into the
// force loop's reduction, force_loop.cpp).
#include "drpack/engine/system.hpp"

#include <omp.h>

#include <algorithm>

namespace drpack {

void System::kick_and_drift() {
  const std::size_t n = particles.size();
  auto& x = particles.position;
  auto& v = particles.velocity;
  auto& w = particles.angular_velocity;
  const auto& f = particles.force;
  const auto& t = particles.torque;
  const auto& inv_m = particles.inv_mass;
  const auto& inv_i = particles.inv_inertia;
  const Vec3 g = gravity;
  const double half = 0.5 * dt_, dt = dt_;
  const bool track = position_at_build_.size() == n;
  const Vec3* ref = position_at_build_.data();
  double max_d2 = max_displacement2_;
  bool finite = true;
  const int nt = threads_for_step();
  const auto& chunks = row_chunks(nt);
  drift_queue_.reset(static_cast<int>(chunks.size()), nt);
#pragma omp parallel num_threads(nt) reduction(max : max_d2) reduction(&& : finite)
  drift_queue_.run(omp_get_thread_num(), [&](int c) {
    for (std::size_t i = chunks[c].lo; i < chunks[c].hi; ++i) {
      v[i] += (f[i] * inv_m[i] + g) * half;
      w[i] += t[i] * (inv_i[i] * half);
      x[i] += v[i] * dt;
      finite = finite && is_finite(v[i]) && is_finite(w[i]);
      if (track) max_d2 = std::max(max_d2, norm2(x[i] - ref[i]));
    }
  });
  if (!finite) throw_not_finite();
  max_displacement2_ = max_d2;
}

// The same kick as kick_and_drift's first half; there it stays fused with the drift so that a
// chunk's particles are streamed once per half step (the large beds are memory-bound).
bool System::half_kick(const RowChunk& rc, double half_dt) {
  auto& v = particles.velocity;
  auto& w = particles.angular_velocity;
  const auto& f = particles.force;
  const auto& tq = particles.torque;
  const auto& inv_m = particles.inv_mass;
  const auto& inv_i = particles.inv_inertia;
  const Vec3 g = gravity;
  bool ok = true;
  for (std::size_t i = rc.lo; i < rc.hi; ++i) {
    v[i] += (f[i] * inv_m[i] + g) * half_dt;
    w[i] += tq[i] * (inv_i[i] * half_dt);
    ok = ok && is_finite(v[i]) && is_finite(w[i]);
  }
  return ok;
}

}  // namespace drpack
