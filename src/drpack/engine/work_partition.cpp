// How a step's rows are cut into chunks for the threads: by work, not rows, and finer than one
// chunk per thread so that the threads can steal from each other.
#include "drpack/engine/own_engine.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <ranges>

namespace drpack {

std::size_t OwnEngine::row_at_work_fraction(double fraction) const {
  // Work, not rows: a row costs its pairs plus the particle's own kicks, drift and gather,
  // guessed at 0.7 of a pair from the one-thread profile; A/B runs could not tell it from pairs
  // alone (docs/PERFORMANCE.md, "The 2-thread ratio: what was wrong and what changed"). Rows alone
  // would give the chunks at the free surface (few partners above) far more particles. Depends
  // only on the list: still deterministic.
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

int OwnEngine::threads_for_step() const { return omp_in_parallel() ? 1 : omp_get_max_threads(); }

const std::vector<OwnEngine::RowChunk>& OwnEngine::row_chunks(int nt) {
  // One chunk per thread would leave a thread idle whenever its core runs slower for a while.
  // Each thread's share is cut into a half, a quarter, an eighth and two sixteenths: the others
  // steal from its back, so what they take is small, while the few cuts keep the spill (about
  // one cell layer per cut) small. One thread needs no cuts at all.
  constexpr std::array<double, 6> cuts{0.0, 0.5, 0.75, 0.875, 0.9375, 1.0};
  const int per_thread = nt == 1 ? 1 : static_cast<int>(cuts.size()) - 1;
  const int nc = per_thread * nt;
  if (chunks_valid_ && static_cast<int>(chunks_.size()) == nc && chunks_.back().hi == s_->particles.size())
    return chunks_;
  const bool listed = pairs_.rows() == s_->particles.size() && pairs_.pairs() > 0;
  const auto start_of = [&](int c) {
    const int t = c / per_thread, k = c % per_thread;
    const double fraction = (t + (per_thread == 1 ? 0.0 : cuts[k])) / nt;
    return listed ? row_at_work_fraction(fraction)
                  : std::min(s_->particles.size(), static_cast<std::size_t>(fraction * s_->particles.size()));
  };
  chunks_.assign(nc, RowChunk{});
  for (int c = 0; c < nc; ++c) {
    RowChunk& rc = chunks_[c];
    rc.lo = start_of(c);
    rc.hi = c + 1 == nc ? s_->particles.size() : start_of(c + 1);
    rc.reach = rc.hi;
    if (listed)
      for (std::size_t i = rc.lo; i < rc.hi; ++i)
        if (pairs_.start[i + 1] > pairs_.start[i])
          rc.reach = std::max<std::size_t>(rc.reach, pairs_.index[pairs_.start[i + 1] - 1] + 1);
  }
  chunk_spill_force_.resize(nc);
  chunk_spill_torque_.resize(nc);
  chunk_wall_load_.resize(nc);
  chunk_wall_dashpots_.resize(nc);
  chunk_shared_dashpots_.resize(nc);
  chunk_dashpot_change_.resize(nc);
  chunk_dashpot_group_.resize(nc);
  chunks_valid_ = true;
  return chunks_;
}

}  // namespace drpack
