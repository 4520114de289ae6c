// Velocity Verlet: the first half kick and the drift (the second half kick is fused into the
// force loop's reduction, force_loop.cpp).
#include "drpack/engine/own_engine.hpp"

#include <omp.h>

#include <algorithm>

namespace drpack {

namespace {
// Half a step's kick, v += dt/2 (F/m + g) and w += dt/2 T/I, for one particle; false when a
// velocity is not finite. The arrays are taken once per loop.
struct HalfKick {
  Vec3* v;
  Vec3* w;
  const Vec3* f;
  const Vec3* t;
  const double* inv_m;
  const double* inv_i;
  Vec3 g;
  double half_dt;
  HalfKick(ParticleStore& p, Vec3 gravity, double half)
      : v(p.velocity.data()),
        w(p.angular_velocity.data()),
        f(p.force.data()),
        t(p.torque.data()),
        inv_m(p.inv_mass.data()),
        inv_i(p.inv_inertia.data()),
        g(gravity),
        half_dt(half) {}
  bool operator()(std::size_t i) const {
    v[i] += (f[i] * inv_m[i] + g) * half_dt;
    w[i] += t[i] * (inv_i[i] * half_dt);
    return is_finite(v[i]) && is_finite(w[i]);
  }
};
}  // namespace

void OwnEngine::kick_and_drift() {
  const std::size_t n = s_->particles.size();
  Vec3* x = s_->particles.position.data();
  const Vec3* v = s_->particles.velocity.data();
  const double dt = s_->time_step;
  const HalfKick kick(s_->particles, s_->gravity, 0.5 * dt);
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
      const bool ok = kick(i);
      x[i] += v[i] * dt;
      finite = finite && ok;
      if (track) max_d2 = std::max(max_d2, norm2(x[i] - ref[i]));
    }
  });
  if (!finite) throw_not_finite();
  max_displacement2_ = max_d2;
}

// The same kick as kick_and_drift's first half; there it stays fused with the drift so that a
// chunk's particles are streamed once per half step (the large beds are memory-bound).
bool OwnEngine::half_kick(const RowChunk& rc, double half_dt) {
  const HalfKick kick(s_->particles, s_->gravity, half_dt);
  bool ok = true;
  for (std::size_t i = rc.lo; i < rc.hi; ++i) ok = kick(i) && ok;
  return ok;
}

}  // namespace drpack
