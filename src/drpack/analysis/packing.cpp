#include "drpack/analysis/packing.hpp"

#include <algorithm>

#include "drpack/analysis/periodic_images.hpp"

namespace drpack {

namespace {
double d_min(std::span<const double> r) { return 2.0 * *std::min_element(r.begin(), r.end()); }
double d_max(std::span<const double> r) { return 2.0 * *std::max_element(r.begin(), r.end()); }

// The spheres the volume measures see: in a periodic cell, with their images across the faces.
ImagedPacking volume_view(std::span<const Vec3> positions, std::span<const double> radii,
                          const Container& box) {
  return with_lateral_images(positions, radii, box.periodic_cell(), d_max(radii));
}
}  // namespace

GrainSizes grain_sizes(std::span<const double> radii) {
  if (radii.empty()) return {};
  return {d_min(radii), d_max(radii)};
}

PackingSumsRequest sums_request(const AnalysisSettings& s, const Container& box, GrainSizes sizes,
                                bool sphere, std::optional<double> core_top) {
  PackingSumsRequest r;
  r.cell = box.periodic_cell();
  r.reach = sizes.d_max;
  r.sphere = sphere;
  r.measurement_sphere = {s.sphere_centre, 0.5 * s.sphere_diameter_dmax * sizes.d_max};
  r.cn_tolerance = s.cn_tolerance_dmin * sizes.d_min;
  r.core = core_top.has_value();
  if (r.core) {
    r.core_region = core_region(box, *core_top, s.core_margin_dmax * sizes.d_max);
    r.layout = block_layout(r.core_region, s.block_dmax * sizes.d_max);
  }
  return r;
}

SphereMeasurement measure_primary(std::span<const Vec3> positions, std::span<const double> radii,
                                  const AnalysisSettings& s, const Container& box) {
  if (radii.empty()) return {};
  const PackingSumsRequest r = sums_request(s, box, grain_sizes(radii), true, std::nullopt);
  const auto cn = contact_counts(positions, radii, r.cn_tolerance, r.cell);
  return sphere_from_sums(packing_sums(positions, radii, cn, r), r);
}

Box3 core_of(std::span<const Vec3> positions, std::span<const double> radii, const AnalysisSettings& s,
             const SpecimenBounds& bounds) {
  const double top = bounds.platen ? *bounds.platen : free_surface_level(positions, radii);
  return core_region(bounds.box, top, s.core_margin_dmax * d_max(radii));
}

CoreMeasurement measure_core_porosity(std::span<const Vec3> positions, std::span<const double> radii,
                                      const AnalysisSettings& s, const SpecimenBounds& bounds) {
  if (radii.empty()) return {};
  const double top = bounds.platen ? *bounds.platen : free_surface_level(positions, radii);
  const PackingSumsRequest r = sums_request(s, bounds.box, grain_sizes(radii), false, top);
  return core_from_sums(packing_sums(positions, radii, {}, r), r);
}

PackingAnalysis analyze_packing(std::span<const Vec3> positions, std::span<const double> radii,
                                const AnalysisSettings& s, const SpecimenBounds& bounds,
                                std::optional<BlockLayout> layout) {
  PackingAnalysis out;
  if (radii.empty()) return out;
  const std::vector<int> cn =
      contact_counts(positions, radii, s.cn_tolerance_dmin * d_min(radii), bounds.box.periodic_cell());
  const ImagedPacking p = volume_view(positions, radii, bounds.box);
  const std::vector<int> cn_all = p.spread<int>(cn);
  const double dm = d_max(radii);
  const MeasurementSphere primary{s.sphere_centre, 0.5 * s.sphere_diameter_dmax * dm};
  out.primary = measure(p.positions, p.radii, cn_all, primary);
  const Box3 core = core_of(positions, radii, s, bounds);
  out.core = measure_core(p.positions, p.radii, cn_all, core,
                          layout ? *layout : block_layout(core, s.block_dmax * dm));
  // The sphere's positions keep it one d_max from every wall and the top, as the paper's sphere is.
  const double top = bounds.platen ? *bounds.platen : bed_height(positions, radii);
  const double sphere_top = bounds.platen ? top : free_surface_level(positions, radii);
  const Box3 room = bounds.box.inset(dm, dm, sphere_top - dm);
  out.primary_spread = sphere_porosity_spread(p.positions, p.radii, room, primary.radius, s.sphere_positions);
  const double layer = s.profile_layer_dmax * dm;
  out.height_profile = height_profile(p.positions, p.radii, bounds.box, top, layer);
  out.wall_profile = wall_distance_profile(p.positions, p.radii, bounds.box, core.lo.z, core.hi.z, layer);
  for (double k : s.rev_diameters_dmax)
    out.rev.push_back(measure(p.positions, p.radii, cn_all, {s.sphere_centre, 0.5 * k * dm}));
  std::vector<std::size_t> inside;  // the particles themselves, not their images
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (norm(p.positions[i] - primary.centre) < primary.radius) inside.push_back(i);
  out.coordination = coordination_stats(cn, inside);
  out.coordination_all = coordination_stats(cn);
  out.cn_size = cn_versus_size(radii, cn, inside);
  out.top = top;
  out.held_by_platen = bounds.platen.has_value();
  out.bulk_porosity = bulk_porosity(positions, radii, bounds.box, top);  // whole spheres: no images
  if (!bounds.box.shape->round()) {
    const Box3 whole{{0.0, 0.0, 0.0}, {bounds.box.lx, bounds.box.ly, top}};
    out.bulk_porosity_se = bulk_standard_error(
        p.positions, p.radii, whole, block_layout(whole, s.block_dmax * dm), bounds.box.has_side_walls());
  }
  return out;
}

}  // namespace drpack
