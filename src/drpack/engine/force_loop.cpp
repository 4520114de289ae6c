// The force evaluation of a step: pair and wall contacts chunk by chunk, then each chunk adds the
// spills that reach into it, in chunk order, and gives the second half kick.
#include "drpack/engine/own_engine.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "drpack/physics/contact_geometry.hpp"

namespace drpack {

void OwnEngine::forces(bool then_kick) {
  const int nt = threads_for_step();
  const auto& chunks = row_chunks(nt);
  const int nc = static_cast<int>(chunks.size());
  thread_too_deep_.assign(nt, 0);  // capacity kept: no allocation after the first
  if (wall_contact_count_.size() != s_->particles.size()) wall_contact_count_.assign(s_->particles.size(), 0);
  pair_queue_.reset(nc, nt);
  reduce_queue_.reset(nc, nt);
  const double half_dt = then_kick ? 0.5 * s_->time_step : 0.0;
  bool finite = true;
  // One parallel region per force evaluation: the chunks' forces, the barrier, then each chunk
  // adds the spills that reach into its rows and (in a step) gives the second half kick.
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    pair_queue_.run(t, [&](int c) { chunk_forces(t, c); });
#pragma omp barrier
    reduce_queue_.run(t, [&](int c) { reduce_and_kick(c, half_dt, finite); });
  }
  if (!finite) throw_not_finite();
  for (std::size_t w = 0; w < s_->walls.size(); ++w) {  // in chunk order: deterministic
    Wall& wall = s_->walls[w];
    wall.force = {};
    wall.contacts = 0;
    wall.velocity_response = 0.0;
    for (int c = 0; c < nc; ++c) {
      const WallLoad& load = chunk_wall_load_[c][w];
      wall.force += load.force;
      wall.contacts += load.contacts;
      wall.velocity_response += load.velocity_response;
    }
  }
  for (int t = 0; t < nt; ++t)
    if (thread_too_deep_[t]) throw_too_deep();
}

void OwnEngine::chunk_forces(int t, int c) {
  const RowChunk& rc = chunks_[c];
  std::fill(s_->particles.force.begin() + rc.lo, s_->particles.force.begin() + rc.hi, Vec3{});
  std::fill(s_->particles.torque.begin() + rc.lo, s_->particles.torque.begin() + rc.hi, Vec3{});
  chunk_spill_force_[c].assign(rc.reach - rc.hi, Vec3{});
  chunk_spill_torque_[c].assign(rc.reach - rc.hi, Vec3{});
  // The minimum image as a template parameter: a branch in the hot loop slowed the walled box
  // (measured: docs/PERFORMANCE.md, "The periodic cell's minimum image in the walled box's hot loop").
  if (s_->cell.active())
    pair_forces<true>(t, c);
  else
    pair_forces<false>(t, c);
  wall_forces(t, c);
}

template <bool periodic>
void OwnEngine::pair_forces(int t, int chunk) {
  const RowChunk& rc = chunks_[chunk];
  const Vec3* x = s_->particles.position.data();
  const Vec3* v = s_->particles.velocity.data();
  const Vec3* w = s_->particles.angular_velocity.data();
  const double* r = s_->particles.radius.data();
  const std::uint32_t* start = pairs_.start.data();
  const std::uint32_t* index = pairs_.index.data();
  Vec3* spring = pair_spring_.data();
  Vec3* rolling = pair_rolling_.data();
  const bool rolls = particle_rolling_.active();
  // One batch per thread, in that thread's own memory: with the batches side by side in one
  // array the second thread ran slower on the same rows (measured: docs/PERFORMANCE.md, "The
  // 2-thread ratio: what was wrong and what changed").
  static thread_local ContactBatch b;
  b.worst_excess = 0.0;
  int n = 0;  // the batch's fill, kept in a register: b.size could alias the index stores
  const auto flush = [&] {
    b.size = n;
    s_->particle_law.evaluate(b, s_->time_step, s_->limits.max_overlap_fraction);
    if (rolls) add_rolling_resistance(b);
    scatter(b, rc, chunk_spill_force_[chunk].data(), chunk_spill_torque_[chunk].data());
    n = 0;
  };
  // Gather the touching pairs into batches, evaluate each batch in SIMD, scatter. Branch-free:
  // every pair is written to the next slot, which only advances if the spheres touch (whether
  // they do is data, not a pattern a predictor learns); an open pair loses its history.
  for (std::size_t i = rc.lo; i < rc.hi; ++i) {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = r[i];
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::uint32_t j = index[k];
      Vec3 d = x[j] - xi;
      if constexpr (periodic) d = s_->cell.minimum_image(d);
      const double d2 = norm2(d);
      const double touch = ri + r[j];
      const bool touching = !(d2 >= touch * touch);  // a NaN counts as touching: it must surface
      const int c = n;
      const Vec3 s = spring[k];
      b.dx[c] = d.x, b.dy[c] = d.y, b.dz[c] = d.z, b.d2[c] = d2;
      b.ri[c] = ri, b.rj[c] = r[j];
      b.dvx[c] = vi.x - v[j].x, b.dvy[c] = vi.y - v[j].y, b.dvz[c] = vi.z - v[j].z;
      b.wix[c] = wi.x, b.wiy[c] = wi.y, b.wiz[c] = wi.z;
      b.wjx[c] = w[j].x, b.wjy[c] = w[j].y, b.wjz[c] = w[j].z;
      b.sqrt_m_eff[c] = pair_sqrt_mass_[k];
      b.sx[c] = s.x, b.sy[c] = s.y, b.sz[c] = s.z;
      b.i[c] = static_cast<std::uint32_t>(i), b.j[c] = j, b.slot[c] = k;
      spring[k] = s * static_cast<double>(touching);  // kept, or zeroed; the scatter rewrites it
      if (rolls) rolling[k] = rolling[k] * static_cast<double>(touching);
      n = c + touching;
      if (n == ContactBatch::capacity) flush();
    }
  }
  if (n > 0) flush();
  thread_too_deep_[t] = thread_too_deep_[t] || b.worst_excess > 0.0;
}

void OwnEngine::scatter(const ContactBatch& b, const RowChunk& rc, Vec3* spill_force, Vec3* spill_torque) {
  Vec3* f = s_->particles.force.data();
  Vec3* tq = s_->particles.torque.data();
  Vec3* spring = pair_spring_.data();
  for (int c = 0; c < b.size; ++c) {
    const std::uint32_t i = b.i[c], j = b.j[c];
    const Vec3 force{b.fx[c], b.fy[c], b.fz[c]};
    f[i] += force;
    tq[i] += Vec3{b.tix[c], b.tiy[c], b.tiz[c]};
    const bool own = j < rc.hi;
    Vec3& fj = own ? f[j] : spill_force[j - rc.hi];
    Vec3& tj = own ? tq[j] : spill_torque[j - rc.hi];
    fj -= force;
    tj += Vec3{b.tjx[c], b.tjy[c], b.tjz[c]};
    spring[b.slot[c]] = {b.sx[c], b.sy[c], b.sz[c]};
  }
}

// The rolling moments of a batch's contacts, added to the torques the law gave (on i, and the
// opposite on j); each contact's moment is kept in its own list slot.
void OwnEngine::add_rolling_resistance(ContactBatch& b) {
  const double* m = s_->particles.mass.data();
  for (int c = 0; c < b.size; ++c) {
    const double dist = std::sqrt(b.d2[c]);
    const Vec3 n = Vec3{b.dx[c], b.dy[c], b.dz[c]} * (1.0 / dist);
    const double r_eff = b.ri[c] * b.rj[c] / (b.ri[c] + b.rj[c]);
    const double overlap = b.ri[c] + b.rj[c] - dist;
    const double inertia = 1.0 / (1.0 / rolling_inertia_about_contact(m[b.i[c]], b.ri[c]) +
                                  1.0 / rolling_inertia_about_contact(m[b.j[c]], b.rj[c]));
    const RollingContact rc{n,
                            {b.wix[c] - b.wjx[c], b.wiy[c] - b.wjy[c], b.wiz[c] - b.wjz[c]},
                            -dot(Vec3{b.fx[c], b.fy[c], b.fz[c]}, n),
                            s_->particle_law.normal_stiffness(overlap, r_eff),
                            r_eff,
                            inertia};
    const Vec3 moment = particle_rolling_.evaluate(rc, pair_rolling_[b.slot[c]], s_->time_step);
    b.tix[c] += moment.x, b.tiy[c] += moment.y, b.tiz[c] += moment.z;
    b.tjx[c] -= moment.x, b.tjy[c] -= moment.y, b.tjz[c] -= moment.z;
  }
}

void OwnEngine::wall_forces(int t, int chunk) {
  chunk_wall_load_[chunk].assign(s_->walls.size(), WallLoad{});
  chunk_wall_dashpots_[chunk].clear();
  bool too_deep = false;
  for (std::size_t wi = 0; wi < s_->walls.size(); ++wi)
    chunk_wall_load_[chunk][wi] =
        s_->walls[wi].law.visit([&](const auto& law) { return wall_contacts(law, wi, chunk, too_deep); });
  thread_too_deep_[t] = thread_too_deep_[t] || too_deep;
}

// One wall's contacts with one chunk's particles, under the wall's law `law` (ContactLaw::visit).
template <class Law>
OwnEngine::WallLoad OwnEngine::wall_contacts(const Law& law, std::size_t wi, int chunk, bool& too_deep) {
  const RowChunk& rc = chunks_[chunk];
  Vec3* f = s_->particles.force.data();
  Vec3* tq = s_->particles.torque.data();
  const double limit = s_->limits.max_overlap_fraction;
  const Wall& wall = s_->walls[wi];
  WallContacts& wc = wall_contacts_[wi];
  const Vec3 wall_velocity = wall.normal * wall.velocity;
  const RollingResistance rolling(wall.law.params());
  WallLoad load;
  // The candidates among this chunk's particles (candidates are sorted).
  const auto& cand = wc.candidates;
  const std::size_t first = std::lower_bound(cand.begin(), cand.end(), rc.lo) - cand.begin();
  const std::size_t last = std::lower_bound(cand.begin() + first, cand.end(), rc.hi) - cand.begin();
  for (std::size_t c = first; c < last; ++c) {
    const std::uint32_t i = wc.candidates[c];
    const ContactGeometry g = wall.contact(s_->particles.position[i], s_->particles.radius[i]);
    if (g.overlap <= 0.0) {
      wc.spring[c] = {};
      wc.rolling[c] = {};
      continue;
    }
    const Vec3 v_rel = contact_relative_velocity(g, s_->particles.velocity[i],
                                                 s_->particles.angular_velocity[i], wall_velocity, {});
    const double r = s_->particles.radius[i];
    const ContactResult res = law.evaluate(g, v_rel, wc.sqrt_mass[c], r, wc.spring[c], s_->time_step);
    if (wall_dashpot_ == DashpotTiming::centred && (res.normal_dashpot > 0.0 || res.shear_dashpot > 0.0))
      chunk_wall_dashpots_[chunk].push_back(
          {i, static_cast<std::uint32_t>(wi), g.normal, g.arm_i, res.normal_dashpot, res.shear_dashpot});
    f[i] += res.force;
    tq[i] += cross(g.normal, res.force) * g.arm_i;
    const double stiffness = law.normal_stiffness(g.overlap, r);
    if (rolling.active()) {
      const RollingContact contact{g.normal,
                                   s_->particles.angular_velocity[i],
                                   res.normal_force,
                                   stiffness,
                                   r,
                                   rolling_inertia_about_contact(s_->particles.mass[i], r)};
      tq[i] += rolling.evaluate(contact, wc.rolling[c], s_->time_step);
    }
    load.force -= res.force;
    ++load.contacts;
    load.velocity_response += stiffness * s_->time_step + law.normal_damping(g.overlap, wc.sqrt_mass[c], r);
    too_deep |= g.overlap > limit * s_->particles.radius[i];
  }
  return load;
}

void OwnEngine::reduce_and_kick(int chunk, double half_dt, bool& finite) {
  auto& f = s_->particles.force;
  auto& tq = s_->particles.torque;
  const RowChunk& rc = chunks_[chunk];
  for (int from = 0; from < chunk; ++from) {  // in chunk order: deterministic
    const RowChunk& o = chunks_[from];
    const Vec3* sf = chunk_spill_force_[from].data();
    const Vec3* st = chunk_spill_torque_[from].data();
    for (std::size_t i = std::max(rc.lo, o.hi); i < std::min(rc.hi, o.reach); ++i) {
      f[i] += sf[i - o.hi];
      tq[i] += st[i - o.hi];
    }
  }
  if (half_dt == 0.0) return;  // not a step: the velocities are full-step ones already
  if (wall_dashpot_ == DashpotTiming::centred) centre_wall_dashpots(chunk, half_dt);
  const bool ok = half_kick(rc, half_dt);
  if (!ok) {
#pragma omp atomic write
    finite = false;
  }
}

// The chunk's spheres on walls get the forces and torques of their wall dashpots evaluated at the
// full-step velocity (physics/centred_dashpot.hpp), and each wall the opposite change.
void OwnEngine::centre_wall_dashpots(int chunk, double half_dt) {
  const auto& contacts = chunk_wall_dashpots_[chunk];
  if (contacts.empty()) return;
  // A sphere on one wall (nearly all of them) is centred where its contact stands. The few on
  // several walls (edges, corners) are grouped by a sort of their contacts alone: particle, then
  // wall. A sort of all the contacts was a visible part of a walled box's step (measured:
  // docs/PERFORMANCE.md, "The core measured in closed form; wall dashpots centred without a sort").
  std::uint8_t* count = wall_contact_count_.data();  // zero outside this function
  for (const WallDashpot& k : contacts) ++count[k.particle];
  auto& change = chunk_dashpot_change_[chunk];
  change.resize(contacts.size());
  auto& shared = chunk_shared_dashpots_[chunk];
  shared.clear();
  for (std::uint32_t e = 0; e < contacts.size(); ++e)
    if (count[contacts[e].particle] == 1)
      centre_sphere_dashpots({&contacts[e], 1}, {&e, 1}, change, half_dt);
    else
      shared.push_back(e);
  for (const WallDashpot& k : contacts) count[k.particle] = 0;
  std::sort(shared.begin(), shared.end(), [&](std::uint32_t a, std::uint32_t b) {
    const WallDashpot &ka = contacts[a], &kb = contacts[b];
    return ka.particle != kb.particle ? ka.particle < kb.particle : ka.wall < kb.wall;
  });
  auto& group = chunk_dashpot_group_[chunk];
  for (std::size_t begin = 0, end = 0; begin < shared.size(); begin = end) {
    group.clear();
    while (end < shared.size() && contacts[shared[end]].particle == contacts[shared[begin]].particle)
      group.push_back(contacts[shared[end++]]);
    centre_sphere_dashpots(group, {shared.data() + begin, end - begin}, change, half_dt);
  }
  // Each wall takes its contacts' changes in the order they were found (by particle): the same
  // sums, bit for bit, whichever of its spheres touch other walls too.
  std::vector<WallLoad>& load = chunk_wall_load_[chunk];
  for (std::size_t e = 0; e < contacts.size(); ++e) load[contacts[e].wall].force -= change[e];
}

// One sphere's wall contacts (all of them, walls in order); each one's change of force goes to
// change[entry], entries[k] being the chunk's index of mine[k].
void OwnEngine::centre_sphere_dashpots(std::span<const WallDashpot> mine,
                                       std::span<const std::uint32_t> entries, std::vector<Vec3>& change,
                                       double half_dt) {
  const std::uint32_t i = mine[0].particle;
  const double inertia = 1.0 / s_->particles.inv_inertia[i];
  const ForceTorque centred =
      drpack::centre_wall_dashpots(mine, s_->particles.mass[i], inertia, s_->gravity,
                                   {s_->particles.force[i], s_->particles.torque[i]}, half_dt);
  if (mine.size() == 1) {  // the one contact made the whole change
    change[entries[0]] = centred.force - s_->particles.force[i];
  } else {
    const Vec3 acceleration = centred.force * s_->particles.inv_mass[i] + s_->gravity;
    const Vec3 angular_acceleration = centred.torque * s_->particles.inv_inertia[i];
    for (std::size_t k = 0; k < mine.size(); ++k)
      change[entries[k]] = centred_force_change(mine[k], acceleration, angular_acceleration, half_dt);
  }
  s_->particles.force[i] = centred.force;
  s_->particles.torque[i] = centred.torque;
}

}  // namespace drpack
