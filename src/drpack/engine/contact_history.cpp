// Neighbour lists and the contact history they carry: when to rebuild, the spatial reordering,
// and the tangential springs' records that survive rebuilds, reorderings and restarts.
#include "drpack/engine/system.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/neighbor/cell_grid.hpp"

namespace drpack {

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
  // Back into the periodic cell: between rebuilds a particle strays from it by at most half the skin.
  if (periodic_.active())
    for (Vec3& x : particles.position) x = periodic_.wrap(x);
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
  grid.build(particles.position, 2.0 * particles.max_radius() + skin_, periodic_);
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
  particles.for_each_field(permute);
  for (PairHistory& h : pairs) {
    h.i = new_index[h.i];
    h.j = new_index[h.j];
    if (h.i > h.j) {  // the pair is stored from the lower index: its spring changes sign
      std::swap(h.i, h.j);
      h.spring = -h.spring;
      h.rolling = -h.rolling;  // it opposes w_i - w_j
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const PairHistory& a, const PairHistory& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  for (WallHistory& h : wall_records) h.i = new_index[h.i];
}

void System::build_lists(std::span<const Vec3> positions, std::span<const double> wall_offsets) {
  const std::size_t n = particles.size();
  check_periods();
  build_half_list(positions, particles.radius, skin_, pairs_, periodic_);
  chunks_valid_ = false;
  pair_spring_.assign(pairs_.pairs(), Vec3{});
  pair_rolling_.assign(pairs_.pairs(), Vec3{});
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
    Wall at_build = walls[w];  // the wall's surface where it stood when the lists were built
    at_build.offset = wall_offsets[w];
    for (std::size_t i = 0; i < n; ++i) {
      const double gap = at_build.gap(positions[i]);
      if (gap < particles.radius[i] + skin_) {
        wc.candidates.push_back(static_cast<std::uint32_t>(i));
        wc.sqrt_mass.push_back(std::sqrt(particles.mass[i]));
      }
    }
    wc.spring.assign(wc.candidates.size(), Vec3{});
    wc.rolling.assign(wc.candidates.size(), Vec3{});
  }
}

void System::check_periods() const {
  if (!periodic_.active() || particles.size() == 0) return;
  const double reach = 2.0 * (2.0 * particles.max_radius() + skin_);
  for (int a = 0; a < 2; ++a)
    if (periodic_.periodic(a) && !(periodic_.period(a) > reach))
      throw SimulationError(
          fmt::format("the periodic cell's {} period {:.4g} mm is not above twice the longest interaction "
                      "({:.4g} mm): a particle would touch two images of another",
                      a == 0 ? "x" : "y", periodic_.period(a) * 1e3, reach * 1e3));
}

void System::inject(const std::vector<PairHistory>& pairs, const std::vector<WallHistory>& walls_history) {
  for (const PairHistory& h : pairs) {
    const long k = h.i < pairs_.rows() ? pairs_.find(h.i, h.j) : -1;
    if (k < 0) throw SimulationError("contact history: a touching pair is missing from the neighbour list");
    pair_spring_[k] = h.spring;
    pair_rolling_[k] = h.rolling;
  }
  for (const WallHistory& h : walls_history) {
    if (h.wall >= wall_contacts_.size()) continue;  // the wall was removed
    auto& wc = wall_contacts_[h.wall];
    const auto it = std::lower_bound(wc.candidates.begin(), wc.candidates.end(), h.i);
    if (it == wc.candidates.end() || *it != h.i)
      throw SimulationError("contact history: a touching wall contact is missing from its candidates");
    wc.spring[it - wc.candidates.begin()] = h.spring;
    wc.rolling[it - wc.candidates.begin()] = h.rolling;
  }
}

std::vector<System::PairHistory> System::pair_history() const {
  std::vector<PairHistory> out;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k)
      if (pair_spring_[k] != Vec3{} || pair_rolling_[k] != Vec3{})
        out.push_back({static_cast<std::uint32_t>(i), pairs_.index[k], pair_spring_[k], pair_rolling_[k]});
  return out;
}

std::vector<System::WallHistory> System::wall_history() const {
  std::vector<WallHistory> out;
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w)
    for (std::size_t c = 0; c < wall_contacts_[w].candidates.size(); ++c)
      if (wall_contacts_[w].spring[c] != Vec3{} || wall_contacts_[w].rolling[c] != Vec3{})
        out.push_back({static_cast<std::uint32_t>(w), wall_contacts_[w].candidates[c],
                       wall_contacts_[w].spring[c], wall_contacts_[w].rolling[c]});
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

}  // namespace drpack
