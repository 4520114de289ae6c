#include "drpack/analysis/coordination.hpp"

#include <algorithm>
#include <cmath>

#include "drpack/analysis/exponential_fit.hpp"
#include "drpack/neighbor/verlet_list.hpp"

namespace drpack {

std::vector<int> contact_counts(std::span<const Vec3> positions, std::span<const double> radii,
                                double gap_tolerance, const PeriodicCell& cell) {
  NeighborList list;
  // The list holds pairs with gap < skin; the tolerance is "at most", so widen by one ulp-ish.
  build_half_list(positions, radii, gap_tolerance * (1.0 + 1e-12), list, cell);
  std::vector<int> cn(positions.size(), 0);
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t j : list.row(i)) {
      ++cn[i];
      ++cn[j];
    }
  return cn;
}

namespace {
template <class Fn>
void for_each_in(std::span<const std::size_t> subset, std::size_t n, Fn&& fn) {
  if (subset.empty())
    for (std::size_t i = 0; i < n; ++i) fn(i);
  else
    for (std::size_t i : subset) fn(i);
}
}  // namespace

CoordinationStats coordination_stats(std::span<const int> contacts, std::span<const std::size_t> subset) {
  CoordinationStats s;
  long sum = 0, n0 = 0, n1 = 0;
  for_each_in(subset, contacts.size(), [&](std::size_t i) {
    const int c = contacts[i];
    sum += c;
    if (c == 0) ++n0;
    if (c == 1) ++n1;
    if (static_cast<std::size_t>(c) >= s.histogram.size()) s.histogram.resize(c + 1, 0);
    ++s.histogram[c];
    ++s.particles;
  });
  if (s.particles == 0) return s;
  s.mean = static_cast<double>(sum) / s.particles;
  const long active = static_cast<long>(s.particles) - n0 - n1;
  s.mechanical = active > 0 ? static_cast<double>(sum - n1) / active : 0.0;
  return s;
}

CnSizeRelation cn_versus_size(std::span<const double> radii, std::span<const int> contacts,
                              std::span<const std::size_t> subset, int bins, std::size_t min_particles) {
  CnSizeRelation out;
  if (radii.empty() || bins < 1) return out;
  double r_min = radii[0], r_max = radii[0];
  for_each_in(subset, radii.size(), [&](std::size_t i) {
    r_min = std::min(r_min, radii[i]);
    r_max = std::max(r_max, radii[i]);
  });
  const double hi = r_max / r_min;
  out.bins.resize(bins);
  std::vector<long> sums(bins, 0);
  for (int b = 0; b < bins; ++b) {
    out.bins[b].d_ratio_lo = 1.0 + (hi - 1.0) * b / bins;
    out.bins[b].d_ratio_hi = 1.0 + (hi - 1.0) * (b + 1) / bins;
    out.bins[b].d_ratio_mid = 0.5 * (out.bins[b].d_ratio_lo + out.bins[b].d_ratio_hi);
  }
  for_each_in(subset, radii.size(), [&](std::size_t i) {
    int b = hi > 1.0 ? static_cast<int>((radii[i] / r_min - 1.0) / (hi - 1.0) * bins) : 0;
    b = std::clamp(b, 0, bins - 1);
    ++out.bins[b].particles;
    sums[b] += contacts[i];
  });
  std::vector<double> x, y;
  for (int b = 0; b < bins; ++b) {
    SizeBin& bin = out.bins[b];
    if (bin.particles > 0) bin.mean_cn = static_cast<double>(sums[b]) / bin.particles;
    bin.used_in_fit = bin.particles >= min_particles;
    if (bin.used_in_fit) {
      x.push_back(bin.d_ratio_mid);
      y.push_back(bin.mean_cn);
    }
  }
  if (x.size() >= 2) {
    const ExponentialFit fit = fit_exponential(x, y, /*with_offset=*/false);
    out.a = fit.b;
    out.b = fit.c;
    out.r2 = fit.r2;
  }
  return out;
}

}  // namespace drpack
