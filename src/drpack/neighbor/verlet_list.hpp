#pragma once
// Half Verlet list (each pair once, i < j) in compressed rows: the neighbours of i are
// index[start[i] .. start[i+1]), sorted. A pair is listed when the surface gap is below the
// skin, so the list stays valid until some particle has moved more than half the skin. In a
// periodic cell the gap is that of the minimum image.
#include <cstdint>
#include <span>
#include <vector>

#include "drpack/core/periodic_cell.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

struct NeighborList {
  std::vector<std::uint32_t> start;  // size N + 1
  std::vector<std::uint32_t> index;

  std::size_t rows() const { return start.empty() ? 0 : start.size() - 1; }
  std::size_t pairs() const { return index.size(); }
  std::span<const std::uint32_t> row(std::size_t i) const {
    return {index.data() + start[i], index.data() + start[i + 1]};
  }
  // Position of pair (i, j) in index[], or -1: a binary search in row i.
  long find(std::uint32_t i, std::uint32_t j) const;
};

// Pairs with |xi - xj| < ri + rj + skin, through a cell grid (never all pairs).
void build_half_list(std::span<const Vec3> positions, std::span<const double> radii, double skin,
                     NeighborList& out, const PeriodicCell& cell = {});

// All pairs, O(N^2): the reference the tests compare the cell-list build against.
void build_half_list_brute_force(std::span<const Vec3> positions, std::span<const double> radii, double skin,
                                 NeighborList& out, const PeriodicCell& cell = {});

}  // namespace drpack
