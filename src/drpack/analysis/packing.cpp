#include "drpack/analysis/packing.hpp"

#include <algorithm>

namespace drpack {

namespace {
double d_min(std::span<const double> r) { return 2.0 * *std::min_element(r.begin(), r.end()); }
double d_max(std::span<const double> r) { return 2.0 * *std::max_element(r.begin(), r.end()); }
}  // namespace

SphereMeasurement measure_primary(std::span<const Vec3> positions, std::span<const double> radii,
                                  const AnalysisSettings& s) {
  if (radii.empty()) return {};
  const auto cn = contact_counts(positions, radii, s.cn_tolerance_dmin * d_min(radii));
  return measure(positions, radii, cn, {s.sphere_centre, 0.5 * s.sphere_diameter_dmax * d_max(radii)});
}

PackingAnalysis analyze_packing(std::span<const Vec3> positions, std::span<const double> radii,
                                const AnalysisSettings& s) {
  PackingAnalysis out;
  if (radii.empty()) return out;
  const auto cn = contact_counts(positions, radii, s.cn_tolerance_dmin * d_min(radii));
  const double dm = d_max(radii);
  const MeasurementSphere primary{s.sphere_centre, 0.5 * s.sphere_diameter_dmax * dm};
  out.primary = measure(positions, radii, cn, primary);
  for (double k : s.rev_diameters_dmax)
    out.rev.push_back(measure(positions, radii, cn, {s.sphere_centre, 0.5 * k * dm}));
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (norm(positions[i] - primary.centre) < primary.radius) inside.push_back(i);
  out.coordination = coordination_stats(cn, inside);
  out.coordination_all = coordination_stats(cn);
  out.cn_size = cn_versus_size(radii, cn, inside);
  return out;
}

}  // namespace drpack
