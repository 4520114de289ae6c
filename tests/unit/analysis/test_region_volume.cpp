#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drpack/analysis/region_volume.hpp"
#include "drpack/core/units.hpp"

// A namespace of its own: its Lattice stays out of the other tests' way in a unity build.
namespace drpack::test_region_volume {
namespace {

constexpr double pi = units::pi;

double ball(double r) { return 4.0 / 3.0 * pi * r * r * r; }

// The Halton sequence's coordinate in one prime base, stepped digit by digit so that millions of points
// stay cheap.
class RadicalInverse {
 public:
  explicit RadicalInverse(int base) : base_(base) {}
  double next() {
    std::size_t k = 0;
    for (; k < digit_.size() && digit_[k] == base_ - 1; ++k) {
      digit_[k] = 0;
      x_ -= (base_ - 1) * scale_[k];
    }
    if (k == digit_.size()) {
      digit_.push_back(0);
      scale_.push_back((k == 0 ? 1.0 : scale_[k - 1]) / base_);
    }
    ++digit_[k];
    x_ += scale_[k];
    return x_;
  }

 private:
  int base_;
  std::vector<int> digit_;
  std::vector<double> scale_;
  double x_ = 0.0;
};

// Quasi-Monte Carlo over the sphere's bounding cube: deterministic; 2^22 points give ~3e-5 of the volume.
template <class Region>
double qmc_volume(const Vec3& c, double r, const Region& inside) {
  const long n = 1L << 22;
  RadicalInverse hx(2), hy(3), hz(5);
  long hits = 0;
  for (long i = 0; i < n; ++i) {
    const Vec3 p = c + r * Vec3{2.0 * hx.next() - 1.0, 2.0 * hy.next() - 1.0, 2.0 * hz.next() - 1.0};
    if (norm2(p - c) <= r * r && inside(p)) ++hits;
  }
  return 8.0 * r * r * r * static_cast<double>(hits) / static_cast<double>(n);
}

double qmc_volume(const Vec3& c, double r, const Box3& box) {
  return qmc_volume(c, r, [&](const Vec3& p) { return box.contains(p); });
}

const Vec3 c{0.1, -0.2, 0.3};
const double r = 0.7;

// A box given in units of the radius about the centre.
Box3 around(const Vec3& lo, const Vec3& hi) { return {c + r * lo, c + r * hi}; }

void expect_matches_qmc(const Box3& box) {
  EXPECT_NEAR(sphere_box_volume(c, r, box), qmc_volume(c, r, box), 1e-4 * ball(r));
}

TEST(SphereBoxVolume, OneFaceMatchesQuasiMonteCarlo) {
  expect_matches_qmc(around({-2, -2, 0.35}, {2, 2, 2}));
}
TEST(SphereBoxVolume, EdgeMatchesQuasiMonteCarlo) { expect_matches_qmc(around({0.3, -0.45, -2}, {2, 2, 2})); }
TEST(SphereBoxVolume, CornerMatchesQuasiMonteCarlo) {
  expect_matches_qmc(around({-0.2, 0.25, -0.4}, {2, 2, 2}));
}
TEST(SphereBoxVolume, ThinSlabMatchesQuasiMonteCarlo) {
  expect_matches_qmc(around({-2, -2, 0.1}, {2, 2, 0.25}));
}
TEST(SphereBoxVolume, SixFacesMatchQuasiMonteCarlo) {
  expect_matches_qmc(around({-0.8, -0.6, -0.7}, {0.5, 0.9, 0.6}));
}
TEST(SphereBoxVolume, BoxInsideSphereMatchesQuasiMonteCarlo) {
  const Box3 box = around({-0.3, -0.25, -0.35}, {0.35, 0.3, 0.2});
  expect_matches_qmc(box);
  EXPECT_NEAR(sphere_box_volume(c, r, box), box.volume(), 1e-14 * ball(r));
}
TEST(SphereBoxVolume, SphereInsideMatchesQuasiMonteCarlo) {
  const Box3 box = around({-1.5, -1.2, -1.01}, {1.1, 3, 1.2});
  expect_matches_qmc(box);
  EXPECT_DOUBLE_EQ(sphere_box_volume(c, r, box), ball(r));
}
TEST(SphereBoxVolume, SphereOutsideMatchesQuasiMonteCarlo) {
  // Inside the bounding cube's corner, but clear of the sphere (0.7 sqrt 3 > 1).
  const Box3 box = around({0.7, 0.7, 0.7}, {2, 2, 2});
  expect_matches_qmc(box);
  EXPECT_EQ(sphere_box_volume(c, r, box), 0.0);
}

TEST(SphereBoxVolume, CapIsClosedForm) {
  const double t = 0.3 * r;  // cap height below the face z = c.z - 0.7 r
  const double cap = pi * t * t * (3.0 * r - t) / 3.0;
  EXPECT_NEAR(sphere_box_volume(c, r, around({-2, -2, -2}, {2, 2, -0.7})), cap, 1e-14 * ball(r));
  EXPECT_NEAR(sphere_box_volume(c, r, around({-2, -2, 0.7}, {2, 2, 2})), cap, 1e-14 * ball(r));
}
TEST(SphereBoxVolume, CentreOnCornerIsAnOctant) {
  EXPECT_NEAR(sphere_box_volume(c, r, around({0, 0, 0}, {2, 2, 2})), ball(r) / 8.0, 1e-14 * ball(r));
  EXPECT_NEAR(sphere_box_volume(c, r, around({-2, 0, -2}, {0, 2, 0})), ball(r) / 8.0, 1e-14 * ball(r));
}
TEST(SphereBoxVolume, CentreOnEdgeIsAQuarter) {
  EXPECT_NEAR(sphere_box_volume(c, r, around({0, -2, 0}, {2, 2, 2})), ball(r) / 4.0, 1e-14 * ball(r));
}
TEST(SphereBoxVolume, FaceThroughCentreIsAHalf) {
  EXPECT_NEAR(sphere_box_volume(c, r, around({-2, 0, -2}, {2, 2, 2})), ball(r) / 2.0, 1e-14 * ball(r));
}

// Boxes that tile the sphere's bounding cube, cut at planes through the sphere, hold all of it.
TEST(SphereBoxVolume, TilingBoxesSumToTheSphere) {
  const std::vector<std::vector<double>> cuts{
      {-1.0, -0.61, -0.05, 0.42, 0.93, 1.0}, {-1.0, -0.72, 0.0, 0.3, 1.0}, {-1.0, -0.2, 0.55, 0.81, 1.0}};
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < cuts[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < cuts[2].size(); ++k)
        sum += sphere_box_volume(
            c, r,
            around({cuts[0][i], cuts[1][j], cuts[2][k]}, {cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]}));
  EXPECT_NEAR(sum, ball(r), 1e-13 * ball(r));
}

// A box that cuts the ball along two axes takes the edge's closed form (four quadrants); split
// through the centre along the third, each half is cut along three and takes the vertex's (eight
// octants, a different integral). The two must agree, on boxes across the ball, beside it, at its
// poles and through its centre (the rectangle's corners inside and out).
TEST(SphereBoxVolume, TheClosedFormOfAnEdgeIsTheIntegralOfItsHalves) {
  const std::vector<std::pair<Vec3, Vec3>> rectangles{
      {{0.3, 0.2, -2}, {2, 2, 2}},          {{-0.35, 0.41, -2}, {0.6, 0.8, 2}},
      {{-0.9, -0.95, -2}, {0.05, 0.97, 2}}, {{0.69, 0.7, -2}, {2, 2, 2}},
      {{-2, -0.999, -2}, {0.0, -0.2, 2}},   {{0.0, 0.0, -2}, {1e-9, 0.5, 2}},
      {{-0.5, 0.0, -2}, {0.5, 1e-7, 2}},    {{0.9, 0.1, -2}, {2, 0.35, 2}}};
  for (const auto& [lo, hi] : rectangles)
    for (int s = 0; s < 3; ++s) {  // the uncut axis each of the three
      const auto on = [s](const Vec3& v) { return Vec3{v[(3 - s) % 3], v[(4 - s) % 3], v[(5 - s) % 3]}; };
      Vec3 mid_lo = lo, mid_hi = hi;
      mid_lo.z = mid_hi.z = 0.0;
      const double whole = sphere_box_volume(c, r, around(on(lo), on(hi)));
      const double halves = sphere_box_volume(c, r, around(on(lo), on(mid_hi))) +
                            sphere_box_volume(c, r, around(on(mid_lo), on(hi)));
      EXPECT_NEAR(whole, halves, 1e-13 * ball(r)) << lo.x << " " << lo.y << " axis " << s;
    }
}

// The vertex's closed form integrates across one axis; swapping the axes changes every term but
// not the volume.
TEST(SphereBoxVolume, DoesNotDependOnTheAxisOrder) {
  const Vec3 lo{-0.83, 0.12, -0.31}, hi{0.41, 0.95, 0.66};
  const auto permuted = [](const Vec3& v, int s) { return Vec3{v[s % 3], v[(s + 1) % 3], v[(s + 2) % 3]}; };
  const Vec3 centre{0.0, 0.0, 0.0};
  const double v0 = sphere_box_volume(centre, 1.0, {lo, hi});
  for (int s = 1; s < 3; ++s)
    EXPECT_NEAR(sphere_box_volume(centre, 1.0, {permuted(lo, s), permuted(hi, s)}), v0, 1e-14);
}

// A cylinder given about the sphere's centre: axis offset (dx, dy) and radius in units of r.
Cylinder3 cylinder_around(double dx, double dy, double radius, double z_lo, double z_hi) {
  return {c + r * Vec3{dx, dy, 0.0}, r * radius, c.z + r * z_lo, c.z + r * z_hi};
}

void expect_matches_qmc(const Cylinder3& cyl) {
  const auto inside = [&](const Vec3& p) {
    return std::hypot(p.x - cyl.axis.x, p.y - cyl.axis.y) < cyl.radius && p.z >= cyl.z_lo && p.z < cyl.z_hi;
  };
  EXPECT_NEAR(sphere_cylinder_volume(c, r, cyl), qmc_volume(c, r, inside), 1e-4 * ball(r));
}

TEST(SphereCylinderVolume, CutByTheCurvedWallMatchesQuasiMonteCarlo) {
  expect_matches_qmc(cylinder_around(1.2, 0.0, 1.5, -2, 2));   // the wall through the sphere
  expect_matches_qmc(cylinder_around(0.1, -0.2, 0.5, -2, 2));  // a thin cylinder through it
  expect_matches_qmc(cylinder_around(1.3, 0.4, 0.6, -2, 2));   // a thin one at its side
}
TEST(SphereCylinderVolume, CutByTheWallAndTheEndsMatchesQuasiMonteCarlo) {
  expect_matches_qmc(cylinder_around(-1.0, 0.5, 1.6, -0.3, 0.55));
  expect_matches_qmc(cylinder_around(0.0, 0.0, 0.8, 0.2, 2));
}
TEST(SphereCylinderVolume, WhollyInsideOrOutsideOrASlab) {
  EXPECT_DOUBLE_EQ(sphere_cylinder_volume(c, r, cylinder_around(0.2, 0.1, 1.3, -2, 2)), ball(r));
  EXPECT_EQ(sphere_cylinder_volume(c, r, cylinder_around(3.0, 0.0, 1.9, -2, 2)), 0.0);
  // A cylinder that holds the sphere sideways cuts it like a slab: half of it above its centre.
  EXPECT_NEAR(sphere_cylinder_volume(c, r, cylinder_around(0.0, 0.0, 1.5, 0.0, 2)), ball(r) / 2,
              1e-14 * ball(r));
  // The axis through the centre, radius r: what lies within r of the axis is the whole ball.
  EXPECT_NEAR(sphere_cylinder_volume(c, r, cylinder_around(0.0, 0.0, 1.0, -2, 2)), ball(r), 1e-13 * ball(r));
}
// A coaxial cylinder of radius a < r leaves outside it the napkin ring of height 2 sqrt(r^2 - a^2),
// whose volume is that of a ball of that height: 4/3 pi (r^2 - a^2)^(3/2).
TEST(SphereCylinderVolume, CoaxialCylinderLeavesTheNapkinRing) {
  for (double a : {0.1, 0.5, 0.9, 0.999}) {
    const double ring = 4.0 / 3.0 * pi * std::pow(r * r * (1.0 - a * a), 1.5);
    EXPECT_NEAR(sphere_cylinder_volume(c, r, cylinder_around(0.0, 0.0, a, -2, 2)), ball(r) - ring,
                1e-13 * ball(r))
        << a;
  }
}

struct Lattice {
  std::vector<Vec3> x;
  std::vector<double> r;
};

// Touching spheres on a cubic lattice (cell a) covering the box plus one cell on every side.
Lattice lattice(const std::vector<Vec3>& basis, double a, double radius, const Box3& box) {
  Lattice l;
  const auto range = [&](int axis, int& first, int& last) {
    first = static_cast<int>(std::floor(box.lo[axis] / a)) - 1;
    last = static_cast<int>(std::ceil(box.hi[axis] / a)) + 1;
  };
  int i0, i1, j0, j1, k0, k1;
  range(0, i0, i1);
  range(1, j0, j1);
  range(2, k0, k1);
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j)
      for (int k = k0; k <= k1; ++k)
        for (const Vec3& b : basis) {
          l.x.push_back((Vec3{double(i), double(j), double(k)} + b) * a);
          l.r.push_back(radius);
        }
  return l;
}

// A box of 3 x 4 x 5 whole cells at an arbitrary offset, its corners 0.31 a from a site so that they lie
// inside a sphere on all three lattices: spheres are cut by faces, edges and corners, and the pieces add
// up to the packing fraction.
double lattice_fraction(const std::vector<Vec3>& basis, double radius_per_cell) {
  const double a = 2.0e-3;
  const Vec3 lo = Vec3{0.11, -0.23, 0.17} * a;
  const Box3 box{lo, lo + Vec3{3, 4, 5} * a};
  const Lattice l = lattice(basis, a, radius_per_cell * a, box);
  return solid_volume_in_box(l.x, l.r, box) / box.volume();
}

TEST(SolidVolumeInBox, SimpleCubicGivesItsPackingFraction) {
  EXPECT_NEAR(lattice_fraction({{0, 0, 0}}, 0.5), pi / 6.0, 1e-9);
}
TEST(SolidVolumeInBox, BodyCentredCubicGivesItsPackingFraction) {
  EXPECT_NEAR(lattice_fraction({{0, 0, 0}, {0.5, 0.5, 0.5}}, std::sqrt(3.0) / 4.0), pi * std::sqrt(3.0) / 8.0,
              1e-9);
}
TEST(SolidVolumeInBox, FaceCentredCubicGivesItsPackingFraction) {
  const std::vector<Vec3> basis{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  EXPECT_NEAR(lattice_fraction(basis, std::sqrt(2.0) / 4.0), pi / (3.0 * std::sqrt(2.0)), 1e-9);
}

TEST(SolidVolumeInBox, IsTheSumOverSpheres) {
  const Box3 box{{0.0, 0.0, 0.0}, {1.0, 0.8, 0.6}};
  std::vector<Vec3> x;
  std::vector<double> radii;
  RadicalInverse hx(2), hy(3), hz(5), hr(7);
  double sum = 0.0;
  for (int i = 0; i < 200; ++i) {
    x.push_back(Vec3{1.4 * hx.next() - 0.2, 1.2 * hy.next() - 0.2, 1.0 * hz.next() - 0.2});
    radii.push_back(0.02 + 0.2 * hr.next());
    sum += sphere_box_volume(x.back(), radii.back(), box);
  }
  EXPECT_GT(sum, 0.0);
  EXPECT_DOUBLE_EQ(solid_volume_in_box(x, radii, box), sum);
  EXPECT_EQ(solid_volume_in_box({}, {}, box), 0.0);
}

TEST(Box3, VolumeAndHalfOpenContainment) {
  const Box3 box{{0.0, 1.0, 2.0}, {1.0, 3.0, 5.0}};
  EXPECT_DOUBLE_EQ(box.volume(), 6.0);
  EXPECT_TRUE(box.contains({0.0, 1.0, 2.0}));
  EXPECT_FALSE(box.contains({1.0, 2.0, 3.0}));
  EXPECT_FALSE(box.contains({0.5, 0.99, 3.0}));
}

}  // namespace
}  // namespace drpack::test_region_volume
