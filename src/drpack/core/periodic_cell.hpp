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
    if (lx > 0.0) d.x -= lx * std::nearbyint(d.x / lx);
    if (ly > 0.0) d.y -= ly * std::nearbyint(d.y / ly);
    return d;
  }
  Vec3 wrap(Vec3 p) const { return {wrap_axis(p.x, lx), wrap_axis(p.y, ly), p.z}; }
  bool operator==(const PeriodicCell&) const = default;

 private:
  static double wrap_axis(double v, double l) {
    if (!(l > 0.0)) return v;
    const double w = v - l * std::floor(v / l);
    return w < l ? w : 0.0;  // a tiny negative v rounds to l: that is 0
  }
};

}  // namespace drpack
