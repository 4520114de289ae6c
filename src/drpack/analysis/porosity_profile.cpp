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
    const double z = k * thickness;
    const Box3 layer{{0.0, 0.0, z}, {box.lx, box.ly, std::min(z + thickness, top)}};
    out.push_back(
        {layer.lo.z, layer.hi.z, 1.0 - solid_volume_in_box(positions, radii, layer) / layer.volume()});
  }
  return out;
}

std::vector<ProfileLayer> wall_distance_profile(std::span<const Vec3> positions,
                                                std::span<const double> radii, const Container& box,
                                                double z_lo, double z_hi, double thickness) {
  const auto inset = [&](double d) { return Box3{{d, d, z_lo}, {box.lx - d, box.ly - d, z_hi}}; };
  const double half = 0.5 * std::min(box.lx, box.ly);
  std::vector<ProfileLayer> out;
  Box3 outer = inset(0.0);
  double solid_outer = solid_volume_in_box(positions, radii, outer);
  const int shells = static_cast<int>(std::ceil(half / thickness - 1e-9));
  for (int k = 1; k <= shells; ++k) {
    const double d = k * thickness, to = std::min(d, half);
    // Whatever is left at the centre when the shells meet is an empty box: volume and solid 0.
    const Box3 inner = inset(to);
    const bool empty = to >= half;
    const double solid_inner = empty ? 0.0 : solid_volume_in_box(positions, radii, inner);
    const double volume = outer.volume() - (empty ? 0.0 : inner.volume());
    out.push_back({d - thickness, to, 1.0 - (solid_outer - solid_inner) / volume});
    outer = inner;
    solid_outer = solid_inner;
  }
  return out;
}

}  // namespace drpack
