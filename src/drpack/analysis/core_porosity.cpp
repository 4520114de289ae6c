#include "drpack/analysis/core_porosity.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

BlockLayout block_layout(const Box3& region, double side) {
  const auto fit = [&](int axis) {
    return std::max(1, static_cast<int>(std::floor((region.hi[axis] - region.lo[axis]) / side)));
  };
  return {fit(0), fit(1), fit(2)};
}

Box3 core_region(const Container& box, double top, double margin) {
  const Box3 core = box.inset(margin, margin, top - margin);
  for (int axis = 0; axis < 3; ++axis)
    if (!(core.hi[axis] > core.lo[axis]))
      throw InputError("measurement.core_margin_dmax",
                       fmt::format("a margin of {:.2f} mm leaves no core in a {:.1f} x {:.1f} mm {} under a "
                                   "bed top at {:.1f} mm",
                                   margin * 1e3, box.lx * 1e3, box.ly * 1e3, box.shape_name(), top * 1e3));
  return core;
}

double free_surface_level(std::span<const Vec3> positions, std::span<const double> radii) {
  return free_surface_level(bed_height(positions, radii),
                            2.0 * *std::max_element(radii.begin(), radii.end()));
}

namespace {

Box3 block(const Box3& region, const BlockLayout& l, int i, int j, int k) {
  const Vec3 size{(region.hi.x - region.lo.x) / l.nx, (region.hi.y - region.lo.y) / l.ny,
                  (region.hi.z - region.lo.z) / l.nz};
  const Vec3 lo{region.lo.x + i * size.x, region.lo.y + j * size.y, region.lo.z + k * size.z};
  // The last block ends exactly on the region's face, so the blocks tile it without a gap.
  const Vec3 hi{i + 1 == l.nx ? region.hi.x : lo.x + size.x, j + 1 == l.ny ? region.hi.y : lo.y + size.y,
                k + 1 == l.nz ? region.hi.z : lo.z + size.z};
  return {lo, hi};
}

// The solid volume in every block, x fastest. Each sphere is added only to the blocks its bounding
// box reaches (one more on each side, for rounding at the faces), in sphere order, so a block's
// sum is the one solid_volume_in_box gives, at a cost linear in the spheres instead of spheres x
// blocks.
std::vector<double> block_solid(std::span<const Vec3> positions, std::span<const double> radii,
                                const Box3& region, const BlockLayout& l) {
  const int n[3] = {l.nx, l.ny, l.nz};
  std::vector<double> solid(static_cast<std::size_t>(l.count()), 0.0);
  for (std::size_t s = 0; s < positions.size(); ++s) {
    int lo[3], hi[3];
    bool outside = false;
    for (int a = 0; a < 3; ++a) {
      const double size = (region.hi[a] - region.lo[a]) / n[a];
      const double c = positions[s][a], r = radii[s];
      outside = outside || c + r <= region.lo[a] || c - r >= region.hi[a];
      lo[a] = std::clamp(static_cast<int>(std::floor((c - r - region.lo[a]) / size)) - 1, 0, n[a] - 1);
      hi[a] = std::clamp(static_cast<int>(std::floor((c + r - region.lo[a]) / size)) + 1, 0, n[a] - 1);
    }
    if (outside) continue;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          solid[static_cast<std::size_t>((k * l.ny + j) * l.nx + i)] +=
              sphere_box_volume(positions[s], radii[s], block(region, l, i, j, k));
  }
  return solid;
}

double mean(std::span<const double> v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The batch means' variance of the mean: the sample variance of the values over their count
// (at least two values).
double variance_of_mean(std::span<const double> v) {
  const double m = mean(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return ss / static_cast<double>((v.size() - 1) * v.size());
}

}  // namespace

std::vector<double> core_sums(std::span<const Vec3> positions, std::span<const double> radii,
                              const Box3& region, const BlockLayout& layout) {
  std::vector<double> sums = block_solid(positions, radii, region, layout);
  sums.push_back(solid_volume_in_box(positions, radii, region));
  sums.push_back(static_cast<double>(
      std::count_if(positions.begin(), positions.end(), [&](const Vec3& x) { return region.contains(x); })));
  return sums;
}

CoreMeasurement core_from_sums(std::span<const double> sums, const Box3& region, const BlockLayout& layout) {
  CoreMeasurement m;
  m.region = region;
  m.layout = layout;
  const auto blocks = static_cast<std::size_t>(layout.count());
  if (sums.size() != blocks + 2) throw SimulationError("the core's sums do not match its blocks");
  m.block_porosity.assign(sums.begin(), sums.begin() + static_cast<std::ptrdiff_t>(blocks));
  for (int k = 0, b = 0; k < layout.nz; ++k)
    for (int j = 0; j < layout.ny; ++j)
      for (int i = 0; i < layout.nx; ++i, ++b)
        m.block_porosity[b] = 1.0 - m.block_porosity[b] / block(region, layout, i, j, k).volume();
  m.porosity.value = 1.0 - sums[blocks] / region.volume();
  if (blocks > 1) m.porosity.standard_error = std::sqrt(variance_of_mean(m.block_porosity));
  m.particles = static_cast<std::size_t>(sums[blocks + 1]);
  return m;
}

CoreMeasurement measure_core(std::span<const Vec3> positions, std::span<const double> radii,
                             std::span<const int> contacts, const Box3& region, const BlockLayout& layout) {
  CoreMeasurement m = core_from_sums(core_sums(positions, radii, region, layout), region, layout);
  const std::size_t blocks = m.block_porosity.size();
  long cn = 0;
  std::vector<double> block_cn(blocks, 0.0), block_count(blocks, 0.0);
  const auto index = [&](const Vec3& x, int axis, int n) {
    const double t = (x[axis] - region.lo[axis]) / (region.hi[axis] - region.lo[axis]);
    return std::clamp(static_cast<int>(t * n), 0, n - 1);
  };
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!contacts.empty() && region.contains(positions[i])) {
      cn += contacts[i];
      const Vec3& x = positions[i];
      const auto b = static_cast<std::size_t>(
          (index(x, 2, layout.nz) * layout.ny + index(x, 1, layout.ny)) * layout.nx + index(x, 0, layout.nx));
      block_cn[b] += contacts[i];
      block_count[b] += 1.0;
    }
  if (m.particles > 0) m.coordination_number = static_cast<double>(cn) / static_cast<double>(m.particles);
  std::vector<double> means;
  for (std::size_t b = 0; b < blocks; ++b)
    if (block_count[b] > 0.0) means.push_back(block_cn[b] / block_count[b]);
  if (means.size() > 1) m.coordination_number_se = std::sqrt(variance_of_mean(means));
  return m;
}

double bulk_standard_error(std::span<const Vec3> positions, std::span<const double> radii, const Box3& region,
                           const BlockLayout& layout, bool walled) {
  const std::vector<double> solid = block_solid(positions, radii, region, layout);
  const auto edge = [](int i, int n) { return i == 0 || i == n - 1; };
  std::map<int, std::vector<double>> groups;  // by (side walls touched) x 3 + (floor, inside, top)
  for (int k = 0, b = 0; k < layout.nz; ++k)
    for (int j = 0; j < layout.ny; ++j)
      for (int i = 0; i < layout.nx; ++i, ++b) {
        const int sides = walled ? edge(i, layout.nx) + edge(j, layout.ny) : 0;
        const int level = k == 0 ? 0 : k == layout.nz - 1 ? 2 : 1;
        groups[3 * sides + level].push_back(1.0 - solid[b] / block(region, layout, i, j, k).volume());
      }
  double variance = 0.0;
  bool measured = false;
  for (const auto& [key, g] : groups) {
    if (g.size() < 2) continue;
    measured = true;
    const double share = static_cast<double>(g.size()) / layout.count();
    variance += share * share * variance_of_mean(g);
  }
  return measured ? std::sqrt(variance) : NAN;
}

double porosity_covariance(const CoreMeasurement& a, const CoreMeasurement& b) {
  const std::size_t blocks = a.block_porosity.size();
  if (!(a.layout == b.layout) || blocks < 2 || b.block_porosity.size() != blocks) return 0.0;
  const double ma = mean(a.block_porosity), mb = mean(b.block_porosity);
  double s = 0.0;
  for (std::size_t k = 0; k < blocks; ++k) s += (a.block_porosity[k] - ma) * (b.block_porosity[k] - mb);
  return s / static_cast<double>((blocks - 1) * blocks);
}

}  // namespace drpack
