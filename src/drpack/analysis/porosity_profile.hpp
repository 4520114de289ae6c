#pragma once
// Porosity profiles that show the wall-affected layers: against height (horizontal layers over
// the whole cross-section) and against distance from the side walls (shells between two inset
// boxes, or two coaxial cylinders in a cylinder, over a height range away from the floor and the top). The
// core margin is read off them.
#include <span>
#include <vector>

#include "drpack/analysis/porosity.hpp"

namespace drpack {

struct ProfileLayer {
  double from = 0.0, to = 0.0;  // m: height, or distance from the nearest side wall
  double porosity = 1.0;
};

// Layers of `thickness` from the floor (z = 0) up to `top`; the last one may be thinner.
std::vector<ProfileLayer> height_profile(std::span<const Vec3> positions, std::span<const double> radii,
                                         const Container& box, double top, double thickness);

// Shells of `thickness` from the side walls inwards, between heights z_lo and z_hi, up to the
// box's half width or the cylinder's radius.
std::vector<ProfileLayer> wall_distance_profile(std::span<const Vec3> positions,
                                                std::span<const double> radii, const Container& box,
                                                double z_lo, double z_hi, double thickness);

}  // namespace drpack
