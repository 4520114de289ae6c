// A laterally periodic packing measured through its images: a region inside the cell sees every
// sphere part the periodic packing puts there, so its porosity is exact whatever the shift of the
// packing against the cell's faces.
#include <gtest/gtest.h>

#include <cmath>

#include "drpack/analysis/core_porosity.hpp"
#include "drpack/analysis/packing.hpp"
#include "drpack/analysis/periodic_images.hpp"
#include "drpack/core/units.hpp"

namespace drpack::test_periodic_images {
namespace {

constexpr double spacing = 2e-3, radius = 0.9e-3;
constexpr int sites = 5;  // a 10 x 10 mm cell, 5 x 5 sites a layer

// A simple cubic lattice of 6 layers, shifted laterally by `shift` and wrapped into the cell, so
// that the spheres of the first row and column cross its faces.
std::vector<Vec3> shifted_lattice(double shift, const PeriodicCell& cell) {
  std::vector<Vec3> x;
  for (int i = 0; i < sites; ++i)
    for (int j = 0; j < sites; ++j)
      for (int k = 0; k < 6; ++k)
        x.push_back(cell.wrap({i * spacing + shift, j * spacing + 0.7 * shift, (k + 0.5) * spacing}));
  return x;
}

TEST(PeriodicImages, TheCoreOfAShiftedLatticeHasItsExactPorosity) {
  const PeriodicCell cell{sites * spacing, sites * spacing};
  const double exact = 1.0 - 4.0 / 3.0 * units::pi * radius * radius * radius / (spacing * spacing * spacing);
  for (double shift : {0.0, 0.3e-3, 1.1e-3, 1.95e-3}) {
    const std::vector<Vec3> x = shifted_lattice(shift, cell);
    const std::vector<double> r(x.size(), radius);
    const ImagedPacking p = with_lateral_images(x, r, cell, 2.0 * radius);
    EXPECT_EQ(p.originals, x.size());
    EXPECT_GT(p.positions.size(), x.size()) << shift;  // the spheres across the faces have images
    // Whole layers 1 to 5 in z, the whole cell laterally: the core of a periodic cell.
    const Box3 core{{0.0, 0.0, spacing}, {cell.lx, cell.ly, 5.0 * spacing}};
    const CoreMeasurement m = measure_core(p.positions, p.radii, {}, core, {5, 5, 2});
    EXPECT_NEAR(m.porosity.value, exact, 1e-12) << shift;
    // Every block is whole periods of the lattice (2 x 2 x 4 mm), so each holds exactly two
    // spheres' volume, however its faces, and the cell's, cut them.
    ASSERT_EQ(m.block_porosity.size(), 50u);
    for (double b : m.block_porosity) EXPECT_NEAR(b, exact, 1e-12) << shift;
    // Without the images the spheres across the faces are lost.
    const CoreMeasurement cut = measure_core(x, r, {}, core, {1, 1, 1});
    if (shift > 0.0) {
      EXPECT_GT(cut.porosity.value, exact + 1e-3) << shift;
    }
  }
}

TEST(PeriodicImages, ValuesFollowTheirParticleAndABoxHasNone) {
  const PeriodicCell cell{10e-3, 10e-3};
  const std::vector<Vec3> x{{0.5e-3, 9.5e-3, 1e-3}, {5e-3, 5e-3, 1e-3}};
  const std::vector<double> r{1e-3, 1e-3};
  const ImagedPacking p = with_lateral_images(x, r, cell, 1e-3);
  ASSERT_EQ(p.positions.size(), 2u + 3u);  // the corner sphere: x, y and the diagonal image
  const std::vector<int> cn{4, 7};
  const std::vector<int> spread = p.spread<int>(cn);
  EXPECT_EQ(spread, (std::vector<int>{4, 7, 4, 4, 4}));
  EXPECT_EQ(with_lateral_images(x, r, PeriodicCell{}, 1e-3).positions.size(), 2u);
}

}  // namespace
}  // namespace drpack::test_periodic_images
