// Neighbour lists and the contact history they carry: when to rebuild, the spatial reordering,
// and the tangential springs' records that survive rebuilds, reorderings and restarts.
#include "drpack/engine/own_engine.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/neighbor/cell_grid.hpp"

namespace drpack {

bool OwnEngine::needs_rebuild() const {
  if (!lists_valid_ || s_->rearranged || s_->skin != skin_at_build_ ||
      pairs_.rows() != s_->particles.size() || wall_contacts_.size() != s_->walls.size())
    return true;
  const double d = std::sqrt(max_displacement2_);
  if (2.0 * d > s_->skin) return true;
  for (std::size_t w = 0; w < s_->walls.size(); ++w)
    if (d + std::fabs(s_->walls[w].offset - wall_contacts_[w].offset_at_build) > s_->skin) return true;
  return false;
}

void OwnEngine::rebuild() {
  // Records only make sense while the particles are the ones the lists were built for.
  const bool same = pairs_.rows() == s_->particles.size();
  auto pairs = same ? pair_history() : std::vector<PairHistory>{};
  auto wall_records = same ? wall_history() : std::vector<WallHistory>{};
  // Back into the periodic cell: between rebuilds a particle strays from it by at most half the skin.
  if (s_->cell.active())
    for (Vec3& x : s_->particles.position) x = s_->cell.wrap(x);
  reorder_spatially(pairs, wall_records);
  std::vector<double> offsets;
  for (const Wall& w : s_->walls) offsets.push_back(w.offset);
  build_lists(s_->particles.position, offsets);
  inject(pairs, wall_records);
  position_at_build_ = s_->particles.position;
  max_displacement2_ = 0.0;
  lists_valid_ = true;
  s_->rearranged = false;
  ++rebuilds_;
}

void OwnEngine::reorder_spatially(std::vector<PairHistory>& pairs, std::vector<WallHistory>& wall_records) {
  const std::size_t n = s_->particles.size();
  CellGrid grid;
  grid.build(s_->particles.position, 2.0 * s_->particles.max_radius() + s_->skin, s_->cell);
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
  s_->particles.for_each_field(permute);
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

void OwnEngine::build_lists(std::span<const Vec3> positions, std::span<const double> wall_offsets) {
  const std::size_t n = s_->particles.size();
  check_periods();
  skin_at_build_ = s_->skin;
  build_half_list(positions, s_->particles.radius, s_->skin, pairs_, s_->cell);
  chunks_valid_ = false;
  pair_spring_.assign(pairs_.pairs(), Vec3{});
  pair_rolling_.assign(pairs_.pairs(), Vec3{});
  pair_sqrt_mass_.resize(pairs_.pairs());
  const double* m = s_->particles.mass.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.index[k];
      pair_sqrt_mass_[k] = std::sqrt(m[i] * m[j] / (m[i] + m[j]));
    }
  wall_contacts_.assign(s_->walls.size(), WallContacts{});
  for (std::size_t w = 0; w < s_->walls.size(); ++w) {
    WallContacts& wc = wall_contacts_[w];
    wc.offset_at_build = wall_offsets[w];
    Wall at_build = s_->walls[w];  // the wall's surface where it stood when the lists were built
    at_build.offset = wall_offsets[w];
    for (std::size_t i = 0; i < n; ++i) {
      const double gap = at_build.gap(positions[i]);
      if (gap < s_->particles.radius[i] + s_->skin) {
        wc.candidates.push_back(static_cast<std::uint32_t>(i));
        wc.sqrt_mass.push_back(std::sqrt(s_->particles.mass[i]));
      }
    }
    wc.spring.assign(wc.candidates.size(), Vec3{});
    wc.rolling.assign(wc.candidates.size(), Vec3{});
  }
}

void OwnEngine::check_periods() const {
  if (!s_->cell.active() || s_->particles.size() == 0) return;
  const double reach = 2.0 * (2.0 * s_->particles.max_radius() + s_->skin);
  for (int a = 0; a < 2; ++a)
    if (s_->cell.periodic(a) && !(s_->cell.period(a) > reach))
      throw SimulationError(
          fmt::format("the periodic cell's {} period {:.4g} mm is not above twice the longest interaction "
                      "({:.4g} mm): a particle would touch two images of another",
                      a == 0 ? "x" : "y", s_->cell.period(a) * 1e3, reach * 1e3));
}

void OwnEngine::inject(const std::vector<PairHistory>& pairs, const std::vector<WallHistory>& walls_history) {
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

std::vector<OwnEngine::PairHistory> OwnEngine::pair_history() const {
  std::vector<PairHistory> out;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k)
      if (pair_spring_[k] != Vec3{} || pair_rolling_[k] != Vec3{})
        out.push_back({static_cast<std::uint32_t>(i), pairs_.index[k], pair_spring_[k], pair_rolling_[k]});
  return out;
}

std::vector<OwnEngine::WallHistory> OwnEngine::wall_history() const {
  std::vector<WallHistory> out;
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w)
    for (std::size_t c = 0; c < wall_contacts_[w].candidates.size(); ++c)
      if (wall_contacts_[w].spring[c] != Vec3{} || wall_contacts_[w].rolling[c] != Vec3{})
        out.push_back({static_cast<std::uint32_t>(w), wall_contacts_[w].candidates[c],
                       wall_contacts_[w].spring[c], wall_contacts_[w].rolling[c]});
  return out;
}

ContactHistory OwnEngine::history() const {
  ContactHistory h{pair_history(), wall_history(), position_at_build_, {}, max_displacement2_};
  for (const WallContacts& wc : wall_contacts_) h.wall_offset_at_build.push_back(wc.offset_at_build);
  return h;
}

void OwnEngine::restore(const ContactHistory& h) {
  pairs_ = NeighborList{};
  wall_contacts_.clear();
  position_at_build_.clear();
  max_displacement2_ = 0.0;
  lists_valid_ = chunks_valid_ = false;
  const std::size_t n = s_->particles.size();
  if (h.position_at_build.size() != n || h.wall_offset_at_build.size() != s_->walls.size()) {
    if (h.position_at_build.empty()) return;  // no lists yet: the first step builds them
    throw SimulationError("contact history: it does not match the specimen's particles and walls");
  }
  build_lists(h.position_at_build, h.wall_offset_at_build);
  inject(h.pairs, h.walls);
  position_at_build_ = h.position_at_build;
  if (h.max_displacement2 >= 0.0) {
    max_displacement2_ = h.max_displacement2;
  } else {
    for (std::size_t i = 0; i < n; ++i)
      max_displacement2_ =
          std::max(max_displacement2_, norm2(s_->particles.position[i] - position_at_build_[i]));
  }
  lists_valid_ = true;
}

}  // namespace drpack
