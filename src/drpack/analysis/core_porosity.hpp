#pragma once
// The specimen's core: the container inset by a margin from the side walls, the floor and the top
// (the platen, or the level of a free surface), so that the wall-affected layers (about one d_max
// thick, docs/RESULTS.md) are left out. Its porosity carries a standard error measured on the
// specimen itself: the spread of equal sub-blocks of the core (batch means), which sees the
// packing's own fluctuations instead of assuming them.
#include <cmath>
#include <span>
#include <vector>

#include "drpack/analysis/porosity.hpp"
#include "drpack/analysis/region_volume.hpp"

namespace drpack {

struct BlockLayout {
  int nx = 1, ny = 1, nz = 1;
  int count() const { return nx * ny * nz; }
  bool operator==(const BlockLayout&) const = default;
};

// As many equal blocks as fit with every side at least `side` (at least one per axis).
BlockLayout block_layout(const Box3& region, double side);

// The core of a bed in the container on a floor at z = 0 under a top at `top`: inset by the margin
// from the side walls (in a cylinder, the square inscribed in the inset circle), the floor and the top.
// Throws InputError("measurement.core_margin_dmax") when the margin leaves no core.
Box3 core_region(const Container& box, double top, double margin);

// The level of a free surface: the highest sphere top less one d_max, since a loose surface is
// rough by about one grain (the top layer's porosity profile rises over that height).
double free_surface_level(std::span<const Vec3> positions, std::span<const double> radii);
// The same from the bed's height (its highest sphere top), where that was measured apart.
inline double free_surface_level(double bed_height, double d_max) { return bed_height - d_max; }

struct CoreMeasurement {
  Box3 region;
  BlockLayout layout;
  PorosityEstimate porosity;           // exact solid volume in the region; error from the blocks
  std::vector<double> block_porosity;  // x fastest, then y, then z
  double coordination_number = 0.0;    // mean CN of the centres inside (0 when contacts are empty)
  // Its standard error: the spread of the blocks' mean CN (each over the centres in it) over
  // sqrt(K), as the porosity's; NaN without contacts or with fewer than two blocks holding centres.
  double coordination_number_se = NAN;
  std::size_t particles = 0;  // centres inside
};

// What the core's porosity adds up over the spheres (so that parts of a packing can be added
// before it is finished): the solid volume in each block (x fastest), then in the region, then the
// centres in the region.
std::vector<double> core_sums(std::span<const Vec3> positions, std::span<const double> radii,
                              const Box3& region, const BlockLayout& layout);
// The porosity, its error and the blocks' porosities from those sums (no CN).
CoreMeasurement core_from_sums(std::span<const double> sums, const Box3& region, const BlockLayout& layout);

// The blocks divide the region evenly, so the core porosity is their mean and its standard error
// their standard deviation over sqrt(K). Blocks are placed relative to the region, so a layout
// reused on a compacted state puts block k over about the same grains.
CoreMeasurement measure_core(std::span<const Vec3> positions, std::span<const double> radii,
                             std::span<const int> contacts, const Box3& region, const BlockLayout& layout);

// The standard error of the bulk porosity: `region` (the container's bounding box below its top)
// cut into the blocks of `layout`, each block grouped by the faces it touches (one or two side
// walls, the floor, the top; `walled` false in a periodic cell, whose lateral faces are none).
// The layers at a wall are looser or denser by construction in every specimen, so only the
// scatter within a group is noise: se^2 = sum over groups of (n_g / n)^2 var_g / n_g, the
// stratified batch means. NaN when no group holds two blocks. Not for a round container (its
// bulk is not a box).
double bulk_standard_error(std::span<const Vec3> positions, std::span<const double> radii, const Box3& region,
                           const BlockLayout& layout, bool walled);

// The covariance of two core porosities from their blocks (block k against block k): states
// compacted from one loose bed share local fluctuations, which partly cancel in Dr. Zero when
// the layouts differ (the estimates are then treated as independent, which overstates the error).
double porosity_covariance(const CoreMeasurement& a, const CoreMeasurement& b);

}  // namespace drpack
