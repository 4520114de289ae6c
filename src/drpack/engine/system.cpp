#include "drpack/engine/system.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <ranges>
#include <tuple>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/neighbor/cell_grid.hpp"
#include "drpack/physics/contact_geometry.hpp"
#include "drpack/physics/time_step.hpp"

namespace drpack {

std::size_t System::row_at_work_fraction(double fraction) const {
  // Work, not rows: a row costs its pairs plus the particle's own kicks, drift and gather,
  // guessed at 0.7 of a pair from the one-thread profile (A/B runs could not tell it from pairs
  // alone, docs/PERFORMANCE.md). Rows alone would give the chunks at the free surface (few
  // partners above) far more particles. Depends only on the list: still deterministic.
  constexpr double particle_cost = 0.7;
  const auto& start = pairs_.start;
  const std::size_t rows = pairs_.rows();
  if (fraction >= 1.0) return rows;
  const auto cost = [&](std::size_t i) {
    return static_cast<double>(start[i]) + particle_cost * static_cast<double>(i);
  };
  const double target = cost(rows) * fraction;
  const auto all = std::views::iota(std::size_t{0}, rows);
  return *std::ranges::partition_point(all, [&](std::size_t i) { return cost(i) < target; });
}

int System::threads_for_step() const { return omp_in_parallel() ? 1 : omp_get_max_threads(); }

const std::vector<System::RowChunk>& System::row_chunks(int nt) {
  // One chunk per thread would leave a thread idle whenever its core runs slower for a while.
  // Each thread's share is cut into a half, a quarter, an eighth and two sixteenths: the others
  // steal from its back, so what they take is small, while the few cuts keep the spill (about
  // one cell layer per cut) small. One thread needs no cuts at all.
  constexpr std::array<double, 6> cuts{0.0, 0.5, 0.75, 0.875, 0.9375, 1.0};
  const int per_thread = nt == 1 ? 1 : static_cast<int>(cuts.size()) - 1;
  const int nc = per_thread * nt;
  if (chunks_valid_ && static_cast<int>(chunks_.size()) == nc && chunks_.back().hi == particles.size())
    return chunks_;
  const bool listed = pairs_.rows() == particles.size() && pairs_.pairs() > 0;
  const auto start_of = [&](int c) {
    const int t = c / per_thread, k = c % per_thread;
    const double fraction = (t + (per_thread == 1 ? 0.0 : cuts[k])) / nt;
    return listed ? row_at_work_fraction(fraction)
                  : std::min(particles.size(), static_cast<std::size_t>(fraction * particles.size()));
  };
  chunks_.assign(nc, RowChunk{});
  for (int c = 0; c < nc; ++c) {
    RowChunk& rc = chunks_[c];
    rc.lo = start_of(c);
    rc.hi = c + 1 == nc ? particles.size() : start_of(c + 1);
    rc.reach = rc.hi;
    if (listed)
      for (std::size_t i = rc.lo; i < rc.hi; ++i)
        if (pairs_.start[i + 1] > pairs_.start[i])
          rc.reach = std::max<std::size_t>(rc.reach, pairs_.index[pairs_.start[i + 1] - 1] + 1);
  }
  chunk_spill_force_.resize(nc);
  chunk_spill_torque_.resize(nc);
  chunk_wall_force_.resize(nc);
  chunk_wall_contacts_.resize(nc);
  chunks_valid_ = true;
  return chunks_;
}

void System::set_skin(double skin) {
  if (!(skin > 0.0)) throw InputError("skin", fmt::format("must be positive, got {}", skin));
  skin_ = skin;
  lists_valid_ = false;
}

double System::critical_time_step() const {
  TimeStepInputs in;
  in.min_mass =
      particles.mass.empty() ? 0.0 : *std::min_element(particles.mass.begin(), particles.mass.end());
  in.particle_particle = particle_law_.params();
  in.has_walls = !walls.empty();
  double dt = drpack::critical_time_step(in);
  for (const Wall& w : walls) dt = std::min(dt, contact_critical_time_step(w.law.params(), in.min_mass));
  return dt;
}

void System::set_time_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("time_step", fmt::format("must be a positive number of seconds, got {}", dt));
  if (particles.size() > 0) {
    const double limit = critical_time_step();
    if (dt > limit)
      throw InputError("time_step",
                       fmt::format("{:.4g} s is above the stability limit {:.4g} s of the stiffest "
                                   "and lightest contact; use at most {:.4g} s",
                                   dt, limit, default_time_step_safety * limit));
  }
  dt_ = dt;
}

void System::set_time_step_from_safety(double safety) {
  if (!(safety > 0.0 && safety <= 1.0))
    throw InputError("time_step_safety", fmt::format("must be in (0, 1], got {}", safety));
  set_time_step(safety * critical_time_step());
}

void System::step() {
  kick_and_drift();
  for (Wall& w : walls)
    if (w.motion) w.motion->advance(w, time_ + dt_, dt_);
  if (needs_rebuild()) rebuild_neighbors();
  forces(/*then_kick=*/true);
  time_ += dt_;
  ++steps_;
}

void System::compute_forces() {
  if (needs_rebuild()) rebuild_neighbors();
  forces(/*then_kick=*/false);
}

[[noreturn]] void System::throw_not_finite() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): a velocity is not finite; reduce the time step",
                  time_, steps_));
}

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

bool System::needs_rebuild() const {
  if (!lists_valid_ || pairs_.rows() != particles.size() || wall_contacts_.size() != walls.size())
    return true;
  const double d = std::sqrt(max_displacement2_);
  if (2.0 * d > skin_) return true;
  for (std::size_t w = 0; w < walls.size(); ++w)
    if (d + std::fabs(walls[w].offset - wall_contacts_[w].offset_at_build) > skin_) return true;
  return false;
}

void System::rebuild_neighbors() {
  // Records only make sense while the particles are the ones the lists were built for.
  const bool same = pairs_.rows() == particles.size();
  auto pairs = same ? pair_history() : std::vector<PairHistory>{};
  auto wall_records = same ? wall_history() : std::vector<WallHistory>{};
  reorder_spatially(pairs, wall_records);
  std::vector<double> offsets;
  for (const Wall& w : walls) offsets.push_back(w.offset);
  build_lists(particles.position, offsets);
  inject(pairs, wall_records);
  position_at_build_ = particles.position;
  max_displacement2_ = 0.0;
  lists_valid_ = true;
  ++rebuilds_;
}

void System::reorder_spatially(std::vector<PairHistory>& pairs, std::vector<WallHistory>& wall_records) {
  const std::size_t n = particles.size();
  CellGrid grid;
  grid.build(particles.position, 2.0 * particles.max_radius() + skin_);
  const auto order = grid.cell_order();  // new index k holds old particle order[k]
  bool identity = true;
  for (std::size_t k = 0; k < n && identity; ++k) identity = order[k] == k;
  if (identity) return;
  std::vector<std::uint32_t> new_index(n);
  for (std::size_t k = 0; k < n; ++k) new_index[order[k]] = static_cast<std::uint32_t>(k);
  const auto permute = [&](auto& field) {
    auto copy = field;
    for (std::size_t k = 0; k < n; ++k) field[k] = copy[order[k]];
  };
  ParticleStore& p = particles;
  permute(p.position), permute(p.velocity), permute(p.angular_velocity), permute(p.force);
  permute(p.torque), permute(p.radius), permute(p.mass), permute(p.inv_mass);
  permute(p.inv_inertia), permute(p.id);
  for (PairHistory& h : pairs) {
    h.i = new_index[h.i];
    h.j = new_index[h.j];
    if (h.i > h.j) {  // the pair is stored from the lower index: its spring changes sign
      std::swap(h.i, h.j);
      h.spring = -h.spring;
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const PairHistory& a, const PairHistory& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  for (WallHistory& h : wall_records) h.i = new_index[h.i];
}

void System::build_lists(std::span<const Vec3> positions, std::span<const double> wall_offsets) {
  const std::size_t n = particles.size();
  build_half_list(positions, particles.radius, skin_, pairs_);
  chunks_valid_ = false;
  pair_spring_.assign(pairs_.pairs(), Vec3{});
  pair_sqrt_mass_.resize(pairs_.pairs());
  const double* m = particles.mass.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.index[k];
      pair_sqrt_mass_[k] = std::sqrt(m[i] * m[j] / (m[i] + m[j]));
    }
  wall_contacts_.assign(walls.size(), WallContacts{});
  for (std::size_t w = 0; w < walls.size(); ++w) {
    WallContacts& wc = wall_contacts_[w];
    wc.offset_at_build = wall_offsets[w];
    for (std::size_t i = 0; i < n; ++i) {
      const double gap = dot(walls[w].normal, positions[i]) - wall_offsets[w];
      if (gap < particles.radius[i] + skin_) {
        wc.candidates.push_back(static_cast<std::uint32_t>(i));
        wc.sqrt_mass.push_back(std::sqrt(particles.mass[i]));
      }
    }
    wc.spring.assign(wc.candidates.size(), Vec3{});
  }
}

void System::inject(const std::vector<PairHistory>& pairs, const std::vector<WallHistory>& walls_history) {
  for (const PairHistory& h : pairs) {
    const long k = h.i < pairs_.rows() ? pairs_.find(h.i, h.j) : -1;
    if (k < 0) throw SimulationError("contact history: a touching pair is missing from the neighbour list");
    pair_spring_[k] = h.spring;
  }
  for (const WallHistory& h : walls_history) {
    if (h.wall >= wall_contacts_.size()) continue;  // the wall was removed
    auto& wc = wall_contacts_[h.wall];
    const auto it = std::lower_bound(wc.candidates.begin(), wc.candidates.end(), h.i);
    if (it == wc.candidates.end() || *it != h.i)
      throw SimulationError("contact history: a touching wall contact is missing from its candidates");
    wc.spring[it - wc.candidates.begin()] = h.spring;
  }
}

std::vector<System::PairHistory> System::pair_history() const {
  std::vector<PairHistory> out;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k)
      if (pair_spring_[k] != Vec3{})
        out.push_back({static_cast<std::uint32_t>(i), pairs_.index[k], pair_spring_[k]});
  return out;
}

std::vector<System::WallHistory> System::wall_history() const {
  std::vector<WallHistory> out;
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w)
    for (std::size_t c = 0; c < wall_contacts_[w].candidates.size(); ++c)
      if (wall_contacts_[w].spring[c] != Vec3{})
        out.push_back(
            {static_cast<std::uint32_t>(w), wall_contacts_[w].candidates[c], wall_contacts_[w].spring[c]});
  return out;
}

System::NeighborState System::neighbor_state() const {
  NeighborState st{pair_history(), wall_history(), position_at_build_, {}};
  for (const WallContacts& wc : wall_contacts_) st.wall_offset_at_build.push_back(wc.offset_at_build);
  return st;
}

void System::restore_neighbor_state(const NeighborState& st) {
  const std::size_t n = particles.size();
  if (st.position_at_build.size() != n || st.wall_offset_at_build.size() != walls.size())
    throw SimulationError("checkpoint: the neighbour state does not match the particles and walls");
  build_lists(st.position_at_build, st.wall_offset_at_build);
  inject(st.pairs, st.walls);
  position_at_build_ = st.position_at_build;
  max_displacement2_ = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    max_displacement2_ = std::max(max_displacement2_, norm2(particles.position[i] - position_at_build_[i]));
  lists_valid_ = true;
}

void System::forces(bool then_kick) {
  const int nt = threads_for_step();
  const auto& chunks = row_chunks(nt);
  const int nc = static_cast<int>(chunks.size());
  thread_too_deep_.assign(nt, 0);  // capacity kept: no allocation after the first
  pair_queue_.reset(nc, nt);
  reduce_queue_.reset(nc, nt);
  const double half_dt = then_kick ? 0.5 * dt_ : 0.0;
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
  for (std::size_t w = 0; w < walls.size(); ++w) {  // in chunk order: deterministic
    walls[w].force = {};
    walls[w].contacts = 0;
    for (int c = 0; c < nc; ++c) {
      walls[w].force += chunk_wall_force_[c][w];
      walls[w].contacts += chunk_wall_contacts_[c][w];
    }
  }
  for (int t = 0; t < nt; ++t)
    if (thread_too_deep_[t]) throw_too_deep();
}

void System::chunk_forces(int t, int c) {
  const RowChunk& rc = chunks_[c];
  std::fill(particles.force.begin() + rc.lo, particles.force.begin() + rc.hi, Vec3{});
  std::fill(particles.torque.begin() + rc.lo, particles.torque.begin() + rc.hi, Vec3{});
  chunk_spill_force_[c].assign(rc.reach - rc.hi, Vec3{});
  chunk_spill_torque_[c].assign(rc.reach - rc.hi, Vec3{});
  pair_forces(t, c);
  wall_forces(t, c);
}

double System::max_overlap_ratio() const {
  double worst = 0.0;
  const auto& x = particles.position;
  const auto& r = particles.radius;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t j : pairs_.row(i))
      worst = std::max(worst, (r[i] + r[j] - norm(x[j] - x[i])) / std::min(r[i], r[j]));
  for (const Wall& w : walls)
    for (std::size_t i = 0; i < particles.size(); ++i)
      worst = std::max(worst, (r[i] - (dot(w.normal, x[i]) - w.offset)) / r[i]);
  return worst;
}

[[noreturn]] void System::throw_too_deep() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): an overlap reached {:.3g} of a radius (limit "
                  "{:.3g}); reduce the time step or the loading rate",
                  time_, steps_, max_overlap_ratio(), limits.max_overlap_fraction));
}

void System::pair_forces(int t, int chunk) {
  const RowChunk& rc = chunks_[chunk];
  const Vec3* x = particles.position.data();
  const Vec3* v = particles.velocity.data();
  const Vec3* w = particles.angular_velocity.data();
  const double* r = particles.radius.data();
  const std::uint32_t* start = pairs_.start.data();
  const std::uint32_t* index = pairs_.index.data();
  Vec3* spring = pair_spring_.data();
  // One batch per thread, in that thread's own memory: with the batches side by side in one
  // array the second thread ran about 15 % slower on the same rows (docs/PERFORMANCE.md).
  static thread_local ContactBatch b;
  b.worst_excess = 0.0;
  int n = 0;  // the batch's fill, kept in a register: b.size could alias the index stores
  const auto flush = [&] {
    b.size = n;
    particle_law_.evaluate(b, dt_, limits.max_overlap_fraction);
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
      const Vec3 d = x[j] - xi;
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
      n = c + touching;
      if (n == ContactBatch::capacity) flush();
    }
  }
  if (n > 0) flush();
  thread_too_deep_[t] = thread_too_deep_[t] || b.worst_excess > 0.0;
}

void System::scatter(const ContactBatch& b, const RowChunk& rc, Vec3* spill_force, Vec3* spill_torque) {
  Vec3* f = particles.force.data();
  Vec3* tq = particles.torque.data();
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

void System::wall_forces(int t, int chunk) {
  const RowChunk& rc = chunks_[chunk];
  chunk_wall_force_[chunk].assign(walls.size(), Vec3{});
  chunk_wall_contacts_[chunk].assign(walls.size(), 0);
  Vec3* f = particles.force.data();
  Vec3* tq = particles.torque.data();
  const double limit = limits.max_overlap_fraction;
  bool too_deep = false;
  for (std::size_t wi = 0; wi < walls.size(); ++wi) {
    const Wall& wall = walls[wi];
    WallContacts& wc = wall_contacts_[wi];
    const Vec3 wall_velocity = wall.normal * wall.velocity;
    Vec3 wall_force{};
    int contacts = 0;
    // The candidates among this chunk's particles (candidates are sorted).
    const auto& cand = wc.candidates;
    const std::size_t first = std::lower_bound(cand.begin(), cand.end(), rc.lo) - cand.begin();
    const std::size_t last = std::lower_bound(cand.begin() + first, cand.end(), rc.hi) - cand.begin();
    for (std::size_t c = first; c < last; ++c) {
      const std::uint32_t i = wc.candidates[c];
      const ContactGeometry g =
          sphere_plane(particles.position[i], particles.radius[i], wall.normal, wall.offset);
      if (g.overlap <= 0.0) {
        wc.spring[c] = {};
        continue;
      }
      const Vec3 v_rel = contact_relative_velocity(g, particles.velocity[i], particles.angular_velocity[i],
                                                   wall_velocity, {});
      const ContactResult res = wall.law.evaluate(g, v_rel, wc.sqrt_mass[c], wc.spring[c], dt_);
      f[i] += res.force;
      tq[i] += cross(g.normal, res.force) * g.arm_i;
      wall_force -= res.force;
      ++contacts;
      too_deep |= g.overlap > limit * particles.radius[i];
    }
    chunk_wall_force_[chunk][wi] = wall_force;
    chunk_wall_contacts_[chunk][wi] = contacts;
  }
  thread_too_deep_[t] = thread_too_deep_[t] || too_deep;
}

void System::reduce_and_kick(int chunk, double half_dt, bool& finite) {
  auto& f = particles.force;
  auto& tq = particles.torque;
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
  if (half_dt == 0.0) return;
  auto& v = particles.velocity;
  auto& w = particles.angular_velocity;
  const auto& inv_m = particles.inv_mass;
  const auto& inv_i = particles.inv_inertia;
  const Vec3 g = gravity;
  bool ok = true;
  for (std::size_t i = rc.lo; i < rc.hi; ++i) {
    v[i] += (f[i] * inv_m[i] + g) * half_dt;
    w[i] += tq[i] * (inv_i[i] * half_dt);
    ok = ok && is_finite(v[i]) && is_finite(w[i]);
  }
  if (!ok) {
#pragma omp atomic write
    finite = false;
  }
}

double System::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    e += 0.5 * particles.mass[i] * norm2(particles.velocity[i]);
    e += 0.5 / particles.inv_inertia[i] * norm2(particles.angular_velocity[i]);
  }
  return e;
}

double System::translational_kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e += 0.5 * particles.mass[i] * norm2(particles.velocity[i]);
  return e;
}

double System::potential_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e -= particles.mass[i] * dot(gravity, particles.position[i]);
  return e;
}

double System::elastic_energy() const {
  double e = 0.0;
  const double kn = particle_law_.params().normal_stiffness;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t j : pairs_.row(i)) {
      const double overlap =
          particles.radius[i] + particles.radius[j] - norm(particles.position[j] - particles.position[i]);
      if (overlap > 0.0) e += 0.5 * kn * overlap * overlap;
    }
  for (const Wall& w : walls)
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double overlap = particles.radius[i] - (dot(w.normal, particles.position[i]) - w.offset);
      if (overlap > 0.0) e += 0.5 * w.law.params().normal_stiffness * overlap * overlap;
    }
  return e;
}

double System::unbalanced_force_ratio() const {
  double unbalanced = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    unbalanced += norm(particles.force[i] + gravity * particles.mass[i]);
    weight += particles.mass[i] * norm(gravity);
  }
  return weight > 0.0 ? unbalanced / weight : 0.0;
}

}  // namespace drpack
