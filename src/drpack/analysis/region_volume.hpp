#pragma once
// Porosity of a box-shaped region (the specimen's core, profile layers) needs the exact solid volume
// of the spheres the region's faces cut, not just a count of the centres inside.
#include <span>

#include "drpack/core/vec3.hpp"

namespace drpack {

// Axis-aligned, lo < hi on every axis, metres.
struct Box3 {
  Vec3 lo, hi;
  double volume() const;
  bool contains(const Vec3& p) const;  // lo <= p < hi on every axis, so boxes that tile share no point
};

// Volume of the sphere (centre, radius) that lies inside the box, for every placement: wholly inside
// or outside, cut by one face (a cap), two faces (an edge, or two opposite faces of a thin slab), three
// or more faces (a corner, a box smaller than the sphere). Exact to ~1e-13 of the sphere's volume.
double sphere_box_volume(const Vec3& centre, double radius, const Box3& box);

// Sum over the spheres, with the cheap cases (wholly inside, wholly outside, cut by the faces of one
// axis only) in closed form. radii[i] belongs to positions[i].
double solid_volume_in_box(std::span<const Vec3> positions, std::span<const double> radii, const Box3& box);

// A vertical cylinder (axis along z through `axis`.x, .y; radius `radius`) between two heights.
struct Cylinder3 {
  Vec3 axis;
  double radius = 0.0, z_lo = 0.0, z_hi = 0.0;
  double volume() const;
};

// Volume of the sphere inside the cylinder: slices across z, each the exact area of the slice's
// disk inside the cylinder's circle, integrated between the heights where the two circles touch.
// Exact to ~1e-13 of the sphere's volume, like sphere_box_volume.
double sphere_cylinder_volume(const Vec3& centre, double radius, const Cylinder3& cylinder);
double solid_volume_in_cylinder(std::span<const Vec3> positions, std::span<const double> radii,
                                const Cylinder3& cylinder);

}  // namespace drpack
