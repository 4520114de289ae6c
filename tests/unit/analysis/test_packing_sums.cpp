// The sphere's and the core's readings as sums over spheres: the sums of two parts of a packing,
// added, finish to the reading of the whole (the parts' spheres imaged across a periodic cell's
// faces on their own), so that each MPI rank can add up its own atoms.
#include <gtest/gtest.h>

#include <algorithm>

#include "drpack/analysis/packing.hpp"
#include "drpack/core/error.hpp"
#include "support/small_box.hpp"

namespace drpack::test_packing_sums {
namespace {

// Touching spheres (2 um gaps, inside the CN's tolerance) on a lattice of 12 x 12 sites a layer
// in the 25 x 25 mm box, shifted so that its first row and column cross the faces, 6 layers.
void touching_lattice(std::vector<Vec3>& x, std::vector<double>& r) {
  const PeriodicCell cell{test::small_box.lx, test::small_box.ly};
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 6; ++k) {
        x.push_back(cell.wrap({(i - 0.3) * 2.002e-3, (j - 0.1) * 2.002e-3, (k + 0.5) * 2.002e-3}));
        r.push_back(k % 2 ? 1.0e-3 : 0.999e-3);
      }
}

TEST(PackingSums, TwoPartsAddUpToTheWholeInAPeriodicCell) {
  Container cell = test::small_box;
  cell.shape = &periodic_shape();
  AnalysisSettings a = test::small_box_analysis();
  a.sphere_centre = {0.0125, 0.0125, 0.006};
  a.sphere_diameter_dmax = 4.0;
  std::vector<Vec3> x;
  std::vector<double> r;
  touching_lattice(x, r);
  const double top = 0.012;
  const PackingSumsRequest request = sums_request(a, cell, grain_sizes(r), true, top);
  const std::vector<int> cn = contact_counts(x, r, request.cn_tolerance, request.cell);
  // Two parts, split across the cell: each holds its spheres, their radii and their CN.
  std::vector<Vec3> xa, xb;
  std::vector<double> ra, rb;
  std::vector<int> ca, cb;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool left = x[i].x < 0.4 * cell.lx;
    (left ? xa : xb).push_back(x[i]);
    (left ? ra : rb).push_back(r[i]);
    (left ? ca : cb).push_back(cn[i]);
  }
  ASSERT_FALSE(xa.empty() || xb.empty());
  std::vector<double> sums = packing_sums(xa, ra, ca, request);
  const std::vector<double> b = packing_sums(xb, rb, cb, request);
  ASSERT_EQ(sums.size(), request.size());
  std::transform(sums.begin(), sums.end(), b.begin(), sums.begin(), std::plus<>());

  const SphereMeasurement sphere = sphere_from_sums(sums, request);
  const SphereMeasurement whole_sphere = measure_primary(x, r, a, cell);
  EXPECT_NEAR(sphere.porosity, whole_sphere.porosity, 1e-12);
  EXPECT_EQ(sphere.coordination_number, whole_sphere.coordination_number);
  EXPECT_EQ(sphere.particles, whole_sphere.particles);
  EXPECT_GT(whole_sphere.particles, 20u);
  EXPECT_GT(whole_sphere.coordination_number, 4.0);

  const CoreMeasurement core = core_from_sums(sums, request);
  const CoreMeasurement whole_core = measure_core_porosity(x, r, a, {cell, top});
  EXPECT_NEAR(core.porosity.value, whole_core.porosity.value, 1e-12);
  EXPECT_NEAR(core.porosity.standard_error, whole_core.porosity.standard_error, 1e-12);
  EXPECT_EQ(core.particles, whole_core.particles);
  EXPECT_GT(whole_core.layout.count(), 1);
  EXPECT_LT(whole_core.porosity.value, 0.9);  // spheres in it
}

TEST(PackingSums, AWholePackingsSumsAreItsMeasures) {
  const SpecimenState s = test::small_box_specimen();
  const AnalysisSettings a = test::small_box_analysis();
  const PackingSumsRequest request =
      sums_request(a, test::small_box, grain_sizes(s.particles.radius), true, 0.03);
  const std::vector<int> cn =
      contact_counts(s.particles.position, s.particles.radius, request.cn_tolerance, request.cell);
  const std::vector<double> sums = packing_sums(s.particles.position, s.particles.radius, cn, request);
  const CoreMeasurement core = core_from_sums(sums, request);
  const CoreMeasurement whole =
      measure_core(s.particles.position, s.particles.radius, {}, request.core_region, request.layout);
  EXPECT_EQ(core.porosity.value, whole.porosity.value);
  EXPECT_EQ(core.block_porosity, whole.block_porosity);
  // A request without the sphere has no sphere to finish.
  PackingSumsRequest core_only = request;
  core_only.sphere = false;
  EXPECT_THROW(
      sphere_from_sums(packing_sums(s.particles.position, s.particles.radius, {}, core_only), core_only),
      SimulationError);
}

}  // namespace
}  // namespace drpack::test_packing_sums
