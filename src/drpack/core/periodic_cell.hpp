#pragma once
// A cell periodic in x and y: the laterally periodic specimen, with a floor and a platen but no
// side walls. Positions wrap into [0, lx) x [0, ly), and the separation of two particles is its
// minimum image, which is the one that can touch while each period exceeds twice the longest
// interaction (checked where the cell is set up). A period of zero: not periodic along that axis.
#include <cmath>

#include "drpack/core/vec3.hpp"

namespace drpack {

struct PeriodicCell {
  double lx = 0.0, ly = 0.0;  // m

  bool active() const { return lx > 0.0 || ly > 0.0; }
  bool periodic(int axis) const { return axis == 0 ? lx > 0.0 : axis == 1 && ly > 0.0; }
  double period(int axis) const { return axis == 0 ? lx : axis == 1 ? ly : 0.0; }

  Vec3 minimum_image(Vec3 d) const {
    if (lx > 0.0) d.x = image_axis(d.x, lx);
    if (ly > 0.0) d.y = image_axis(d.y, ly);
    return d;
  }
  Vec3 wrap(Vec3 p) const { return {wrap_axis(p.x, lx), wrap_axis(p.y, ly), p.z}; }
  bool operator==(const PeriodicCell&) const = default;

 private:
  // d - l nearbyint(d / l), bitwise. The contact loop's separations are within 1.5 periods (the
  // centres wrap into the cell at each list rebuild and move less than the skin between), where
  // that is one subtraction. nearbyint itself is a library call without SSE4.1 (the default
  // x86-64 target), a visible share of a periodic cell's compaction (measured: docs/PERFORMANCE.md,
  // "The periodic cell's minimum image without a library call").
  static double image_axis(double d, double l) {
    const double q = d / l;
    if (std::fabs(q) <= 0.5) return d;  // nearbyint rounds +-0.5 to 0: ties to even
    if (std::fabs(q) < 1.5) return q > 0.0 ? d - l : d + l;
    return d - l * std::nearbyint(q);
  }
  static double wrap_axis(double v, double l) {
    if (!(l > 0.0)) return v;
    const double w = v - l * std::floor(v / l);
    return w < l ? w : 0.0;  // a tiny negative v rounds to l: that is 0
  }
};

}  // namespace drpack
