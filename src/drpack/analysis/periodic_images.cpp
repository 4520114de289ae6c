#include "drpack/analysis/periodic_images.hpp"

namespace drpack {

ImagedPacking with_lateral_images(std::span<const Vec3> positions, std::span<const double> radii,
                                  const PeriodicCell& cell, double reach) {
  ImagedPacking out;
  out.originals = positions.size();
  out.positions.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    out.positions.push_back(cell.wrap(positions[i]));
    out.radii.push_back(radii[i]);
    out.source.push_back(static_cast<std::uint32_t>(i));
  }
  // The shifts that bring a sphere near a face to the far side: -L, 0 or +L along each axis.
  const auto shifts = [&](double v, double period, double(&s)[3]) {
    int n = 0;
    s[n++] = 0.0;
    if (period > 0.0 && v < reach) s[n++] = period;
    if (period > 0.0 && v > period - reach) s[n++] = -period;
    return n;
  };
  for (std::size_t i = 0; i < out.originals; ++i) {
    const Vec3 x = out.positions[i];
    double sx[3], sy[3];
    const int nx = shifts(x.x, cell.lx, sx), ny = shifts(x.y, cell.ly, sy);
    for (int a = 0; a < nx; ++a)
      for (int b = 0; b < ny; ++b) {
        if (a == 0 && b == 0) continue;  // the original
        out.positions.push_back({x.x + sx[a], x.y + sy[b], x.z});
        out.radii.push_back(radii[i]);
        out.source.push_back(static_cast<std::uint32_t>(i));
      }
  }
  return out;
}

}  // namespace drpack
