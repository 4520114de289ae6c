// What a stage reads of its particles, taken in two parts that each see the other's spheres as
// ghosts (as two MPI ranks do): the parts' sums, added, with the higher top, are the whole
// specimen's measures, whether the parts' forces hold the weight (LAMMPS's) or not (drpack's).
#include <gtest/gtest.h>

#include <algorithm>

#include "drpack/analysis/packing.hpp"
#include "drpack/engine/engine.hpp"
#include "support/builders.hpp"
#include "support/small_box.hpp"

namespace drpack::test_state_measures {
namespace {

struct Part {
  std::vector<Vec3> x, v, w, f;
  std::vector<double> r, m, inv_i;
  std::size_t owned = 0;
};

// The spheres on one side of x = split as owned, then every other sphere as a ghost. With
// `weight_in_force` the forces hold the weight, as LAMMPS's do.
Part part_of(const ParticleStore& p, const Vec3& g, double split, bool left, bool weight_in_force) {
  Part out;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < p.size(); ++i) {
      if ((p.position[i].x < split) != (left == (pass == 0))) continue;
      out.x.push_back(p.position[i]);
      out.r.push_back(p.radius[i]);
      if (pass == 1) continue;
      ++out.owned;
      out.v.push_back(p.velocity[i]);
      out.w.push_back(p.angular_velocity[i]);
      out.f.push_back(weight_in_force ? p.force[i] + g * p.mass[i] : p.force[i]);
      out.m.push_back(p.mass[i]);
      out.inv_i.push_back(p.inv_inertia[i]);
    }
  return out;
}

PartSums sums_of(const Part& q, const Vec3& g, bool weight_in_force, const PackingSumsRequest& request) {
  return part_sums({.position = q.x,
                    .radius = q.r,
                    .owned = q.owned,
                    .contact_cell = {},
                    .velocity = q.v,
                    .angular_velocity = q.w,
                    .force = q.f,
                    .mass = q.m,
                    .inv_inertia = q.inv_i,
                    .weight_missing = weight_in_force ? Vec3{} : g,
                    .gravity = norm(g)},
                   request);
}

TEST(StateMeasures, TwoPartsWithGhostsMeasureAsTheWholeSpecimen) {
  // Touching spheres (2 um gaps, inside the CN's tolerance) on a lattice, each with its own
  // velocity, spin and force.
  SpecimenState s = test::small_box_specimen();
  s.particles = {};
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 6; ++k) {
        const double q = 1e-3 * (i + 12 * j + 144 * k);
        const std::size_t n =
            s.particles.add({(i + 0.5) * 2.002e-3, (j + 0.5) * 2.002e-3, (k + 0.5) * 2.002e-3},
                            k % 2 ? 1.0e-3 : 0.999e-3, test::density, {q, -0.5 * q, 0.1});
        s.particles.angular_velocity[n] = {3.0 * q, 1.0, -q};
        s.particles.force[n] = {q * 1e-3, 2e-4, -1e-4 * q};
      }
  const OwnEngine engine;
  AnalysisSettings a = test::small_box_analysis();
  a.sphere_diameter_dmax = 4.0;
  const GrainSizes sizes = grain_sizes(s.particles.radius);
  const PackingSumsRequest request = sums_request(a, test::small_box, sizes, true, 0.012);
  const StateMeasures whole = engine.measure(s, request);
  ASSERT_GT(whole.kinetic_energy, whole.translational_kinetic_energy);
  ASSERT_GT(whole.unbalanced_force_ratio, 0.0);
  for (const bool weight_in_force : {false, true}) {
    const double split = 0.5 * test::small_box.lx;
    PartSums total = sums_of(part_of(s.particles, s.gravity, split, true, weight_in_force), s.gravity,
                             weight_in_force, request);
    const PartSums right = sums_of(part_of(s.particles, s.gravity, split, false, weight_in_force), s.gravity,
                                   weight_in_force, request);
    std::transform(total.sums.begin(), total.sums.end(), right.sums.begin(), total.sums.begin(),
                   std::plus<>());
    total.top = std::max(total.top, right.top);
    const StateMeasures m = measures_from_sums(total, request);
    EXPECT_NEAR(m.kinetic_energy, whole.kinetic_energy, 1e-12 * whole.kinetic_energy);
    EXPECT_NEAR(m.translational_kinetic_energy, whole.translational_kinetic_energy,
                1e-12 * whole.translational_kinetic_energy);
    EXPECT_NEAR(m.unbalanced_force_ratio, whole.unbalanced_force_ratio, 1e-12 * whole.unbalanced_force_ratio);
    EXPECT_EQ(m.bed_height, whole.bed_height);
    EXPECT_EQ(m.bed_height, bed_height(s.particles.position, s.particles.radius));
    EXPECT_EQ(m.sphere.coordination_number, whole.sphere.coordination_number);
    EXPECT_GT(whole.sphere.coordination_number, 4.0);
    EXPECT_NEAR(m.sphere.porosity, whole.sphere.porosity, 1e-12);
    EXPECT_NEAR(m.core.porosity.value, whole.core.porosity.value, 1e-12);
  }
  // And the whole specimen's are the analysis's own reading of it.
  EXPECT_EQ(whole.sphere.porosity,
            measure_primary(s.particles.position, s.particles.radius, a, test::small_box).porosity);
}

}  // namespace
}  // namespace drpack::test_state_measures
