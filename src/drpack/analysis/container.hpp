#pragma once
// The container a specimen is prepared in: the paper's box, a cylindrical mould (a triaxial
// specimen's), or a laterally periodic cell (no side walls: periodic in x and y, a specimen cut
// from an unbounded layer). All stand on the floor z = 0 and are closed at z = lz by a lid, later
// the platen. The cylinder's axis is vertical through (lx/2, ly/2), its diameter lx = ly: its
// bounding box. The periodic cell's periods are lx and ly.
#include <algorithm>
#include <cmath>

#include <limits>

#include "drpack/analysis/region_volume.hpp"
#include "drpack/core/periodic_cell.hpp"
#include "drpack/core/units.hpp"

namespace drpack {

enum class ContainerShape { box, cylinder, periodic };

struct Container {
  double lx = 0.1, ly = 0.1, lz = 0.3;  // m: the box's sides, or the cylinder's bounding box
  ContainerShape shape = ContainerShape::box;

  bool is_cylinder() const { return shape == ContainerShape::cylinder; }
  bool is_periodic() const { return shape == ContainerShape::periodic; }
  // The shape's name in the case file: "box", "cylinder" or "periodic".
  const char* shape_name() const { return is_cylinder() ? "cylinder" : is_periodic() ? "periodic" : "box"; }
  PeriodicCell periodic_cell() const { return is_periodic() ? PeriodicCell{lx, ly} : PeriodicCell{}; }
  double radius() const { return 0.5 * lx; }  // the cylinder's
  Vec3 axis() const { return {0.5 * lx, 0.5 * ly, 0.0}; }
  // The horizontal area inside the side walls, m2.
  double cross_section() const { return is_cylinder() ? units::pi * radius() * radius() : lx * ly; }
  // Distance from a point to the nearest side wall (negative outside; infinite without walls).
  double side_gap(const Vec3& x) const {
    if (is_periodic()) return std::numeric_limits<double>::infinity();
    if (is_cylinder()) return radius() - std::hypot(x.x - 0.5 * lx, x.y - 0.5 * ly);
    return std::min({x.x, lx - x.x, x.y, ly - x.y});
  }
  // The largest box between heights z_lo and z_hi that keeps `margin` from the side walls: the box
  // inset, or the square inscribed in the cylinder's inset circle (the core is a box, so that its
  // volumes stay exact: docs/RESULTS.md). The periodic cell has no side walls to keep from: its
  // whole period. Empty (hi < lo) when the margin leaves nothing.
  Box3 inset(double margin, double z_lo, double z_hi) const {
    if (is_periodic()) return {{0.0, 0.0, z_lo}, {lx, ly, z_hi}};
    if (!is_cylinder()) return {{margin, margin, z_lo}, {lx - margin, ly - margin, z_hi}};
    const double half = (radius() - margin) / std::sqrt(2.0);
    const Vec3 c = axis();
    return {{c.x - half, c.y - half, z_lo}, {c.x + half, c.y + half, z_hi}};
  }
};

}  // namespace drpack
