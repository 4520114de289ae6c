#pragma once
// Coordination number: a contact counts where the surface gap is at most tolerance x d_min
// (paper 2.2: 0.02 d_min). Particle-particle contacts only, so it works on a specimen file.
#include <array>
#include <span>
#include <vector>

#include "drpack/core/periodic_cell.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

// CN of every particle (across the faces of a periodic cell by the minimum image).
std::vector<int> contact_counts(std::span<const Vec3> positions, std::span<const double> radii,
                                double gap_tolerance, const PeriodicCell& cell = {});

struct CoordinationStats {
  double mean = 0.0;
  // Thornton (2000): Z_m = (2C - N1) / (N - N0 - N1), rattlers (CN 0 or 1) left out.
  double mechanical = 0.0;
  std::vector<long> histogram;  // histogram[k]: particles with CN k
  std::size_t particles = 0;
};

// Over the particles listed in `subset` (all when empty).
CoordinationStats coordination_stats(std::span<const int> contacts, std::span<const std::size_t> subset = {});

struct SizeBin {
  double d_ratio_lo = 0, d_ratio_hi = 0, d_ratio_mid = 0;
  std::size_t particles = 0;
  double mean_cn = 0.0;
  bool used_in_fit = false;
};

struct CnSizeRelation {
  std::vector<SizeBin> bins;
  double a = 0.0, b = 0.0, r2 = 0.0;  // CN = a exp(b d/d_min) over the bins used
};

// 10 equal bins of d/d_min; bins with fewer than min_particles are left out of the fit.
CnSizeRelation cn_versus_size(std::span<const double> radii, std::span<const int> contacts,
                              std::span<const std::size_t> subset = {}, int bins = 10,
                              std::size_t min_particles = 10);

}  // namespace drpack
