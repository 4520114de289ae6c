#include "drpack/analysis/porosity_profile.hpp"

#include <algorithm>
#include <cmath>

#include "drpack/analysis/region_volume.hpp"

namespace drpack {

std::vector<ProfileLayer> height_profile(std::span<const Vec3> positions, std::span<const double> radii,
                                         const Container& box, double top, double thickness) {
  std::vector<ProfileLayer> out;
  const int layers = static_cast<int>(std::ceil(top / thickness - 1e-9));  // the last one may be thinner
  for (int k = 0; k < layers; ++k) {
    // The whole bounding box's slab: every sphere of a cylinder lies inside the cylinder anyway.
    const Box3 layer{{0.0, 0.0, k * thickness}, {box.lx, box.ly, std::min((k + 1) * thickness, top)}};
    const double volume = box.cross_section() * (layer.hi.z - layer.lo.z);
    out.push_back({layer.lo.z, layer.hi.z, 1.0 - solid_volume_in_box(positions, radii, layer) / volume});
  }
  return out;
}

std::vector<ProfileLayer> wall_distance_profile(std::span<const Vec3> positions,
                                                std::span<const double> radii, const Container& box,
                                                double z_lo, double z_hi, double thickness) {
  if (!box.has_side_walls()) return {};
  const auto inner = [&](double d) { return box.shape->inner_region(box, d, z_lo, z_hi, positions, radii); };
  const double half = box.shape->deepest_wall_distance(box);
  std::vector<ProfileLayer> out;
  InnerRegion outer = inner(0.0);
  const int shells = static_cast<int>(std::ceil(half / thickness - 1e-9));
  for (int k = 1; k <= shells; ++k) {
    const double d = k * thickness, to = std::min(d, half);
    // Whatever is left at the centre when the shells meet is empty: volume and solid 0.
    const InnerRegion in = to >= half ? InnerRegion{} : inner(to);
    out.push_back({d - thickness, to, 1.0 - (outer.solid - in.solid) / (outer.volume - in.volume)});
    outer = in;
  }
  return out;
}

}  // namespace drpack
